# A program that uses kouxing as an installed library: configure with
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
# where PREFIX is where `cmake --install` put kouxing.
cmake_minimum_required(VERSION 3.25)
project(kouxing_examples LANGUAGES CXX)
find_package(kouxing 0.1 REQUIRED)
add_executable(hello hello.cpp)
target_link_libraries(hello PRIVATE kouxing::kouxing)
