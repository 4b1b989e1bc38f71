# kouxing_support: what every edge and writer shares: bounded file reading, numbers as kouxing
# prints them, the one JSON writer (nlohmann-json, Debian's nlohmann-json3-dev, the JSON library
# tinygltf already uses), the one XML escaper (ICU's UTF-8 macros), and the header-only YAML checks.
find_package(nlohmann_json 3.10 REQUIRED)
add_library(kouxing_support STATIC files.cpp json.cpp xml.cpp)
target_include_directories(kouxing_support PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(kouxing_support PUBLIC nlohmann_json::nlohmann_json PRIVATE ICU::uc kouxing_warnings)
