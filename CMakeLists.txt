cmake_minimum_required(VERSION 3.25)
project(kouxing VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

# kouxing: Mandarin text → a speaking 3D head. Module graph (one way):
#   frontend → visemes → coart → muscle (Controls schema) → render → kouxing (cli)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every library is linked into libkouxing.so (the public API) as well as into the programs.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(KOUXING_WERROR "Treat warnings as errors" OFF)
option(KOUXING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KOUXING_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(KOUXING_BUILD_TESTS "Build the test suite" ON)
option(KOUXING_BUILD_BENCH "Build the benchmarks" ON)
option(KOUXING_BUILD_PYTHON "Build the Python module when pybind11 is there" ON)

find_package(ICU 72 REQUIRED COMPONENTS uc i18n)
find_package(yaml-cpp REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_library(kouxing_warnings INTERFACE)
target_compile_options(kouxing_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow $<$<BOOL:${KOUXING_WERROR}>:-Werror>)
# GCC 12 reports -Wrestrict false positives inside std::string at -O2 and above (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(kouxing_warnings INTERFACE -Wno-restrict)
endif()
if(KOUXING_SANITIZE)
  # -O1, as the AddressSanitizer's authors advise: the checks are the same, and the tests (which
  # render, calibrate and speak under the sanitizers) run about three times faster than at -O0.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(KOUXING_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(support)
add_subdirectory(frontend)
add_subdirectory(visemes)
add_subdirectory(coart)
add_subdirectory(alive)
add_subdirectory(muscle)
add_subdirectory(gltf)
add_subdirectory(export)
add_subdirectory(render)
add_subdirectory(speech)
add_subdirectory(helper)
add_subdirectory(media)
add_subdirectory(pipeline)
add_subdirectory(viewer)
add_subdirectory(serve)
add_subdirectory(tools)
add_subdirectory(cli)

# The public library: libkouxing.so, one header <kouxing/kouxing.h> (include/), everything else
# linked in privately and hidden (--exclude-libs), so that a program needs only the header and the
# library. The version is generated from the project's.
configure_file(include/kouxing/version.h.in ${PROJECT_BINARY_DIR}/include/kouxing/version.h @ONLY)
add_library(kouxing_shared SHARED pipeline/api.cpp)
add_library(kouxing::kouxing ALIAS kouxing_shared)
set_target_properties(kouxing_shared PROPERTIES OUTPUT_NAME kouxing EXPORT_NAME kouxing VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR} LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(kouxing_shared PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(kouxing_shared PRIVATE kouxing_pipeline kouxing_warnings)
target_link_options(kouxing_shared PRIVATE -Wl,--exclude-libs,ALL)
if(NOT KOUXING_SANITIZE AND NOT KOUXING_FUZZ)  # clang's sanitizers leave their runtime to the program
  target_link_options(kouxing_shared PRIVATE -Wl,--no-undefined)
endif()
target_compile_features(kouxing_shared PUBLIC cxx_std_20)

# The Python module over the public API (pybind11, Debian's pybind11-dev), when it is there.
if(KOUXING_BUILD_PYTHON AND NOT KOUXING_FUZZ AND NOT KOUXING_SANITIZE)
  # Debian's Python, whose dist-packages hold NumPy (python3-numpy), over another one on PATH
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python3_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 or Python's headers not found: no Python module")
  endif()
endif()

# Data next to the executable: build/assets/ holds the tables and the generated lexicon.
set(KOUXING_DATA_DIR ${CMAKE_BINARY_DIR}/assets)
set(UNIHAN_DIR /usr/share/unicode CACHE PATH "Where unicode-data keeps Unihan")
set(RIME_DIR /usr/share/rime-data CACHE PATH "Where rime-data-luna-pinyin, rime-data-terra-pinyin and rime-essay live")
foreach(part Readings Variants)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/data/Unihan_${part}.txt
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/data
    COMMAND sh -c "bzcat \"$1\" > \"$2\"" unpack ${UNIHAN_DIR}/Unihan_${part}.txt.bz2 ${CMAKE_BINARY_DIR}/data/Unihan_${part}.txt
    DEPENDS ${UNIHAN_DIR}/Unihan_${part}.txt.bz2
    COMMENT "Unpacking Unihan_${part}"
    VERBATIM)
endforeach()
add_custom_command(OUTPUT ${KOUXING_DATA_DIR}/lexicon.bin
  COMMAND ${CMAKE_COMMAND} -E make_directory ${KOUXING_DATA_DIR}
  COMMAND lexgen ${CMAKE_BINARY_DIR}/data/Unihan_Readings.txt ${CMAKE_BINARY_DIR}/data/Unihan_Variants.txt
          ${RIME_DIR}/luna_pinyin.dict.yaml ${RIME_DIR}/terra_pinyin.dict.yaml ${RIME_DIR}/essay.txt
          ${CMAKE_SOURCE_DIR}/assets/lexicon.yaml ${KOUXING_DATA_DIR}/lexicon.bin
  DEPENDS lexgen ${CMAKE_BINARY_DIR}/data/Unihan_Readings.txt ${CMAKE_BINARY_DIR}/data/Unihan_Variants.txt
          ${CMAKE_SOURCE_DIR}/assets/lexicon.yaml ${RIME_DIR}/luna_pinyin.dict.yaml ${RIME_DIR}/terra_pinyin.dict.yaml
          ${RIME_DIR}/essay.txt
  COMMENT "Building the pronunciation lexicon"
  VERBATIM)
# The default head (tools/headprep.cpp) from Debian's assimp-testmodels, converted by assimp;
# headprep writes the head and its uncalibrated rig, and tools/rigcal (below) fits the rig's
# maxima to the lip targets.
set(HUMAN_ZAE /usr/share/assimp/models/Collada/human.zae CACHE FILEPATH "The MakeHuman test model")
add_custom_command(OUTPUT ${KOUXING_DATA_DIR}/head.glb ${KOUXING_DATA_DIR}/head.uncalibrated.rig.yaml
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/data ${KOUXING_DATA_DIR}
  COMMAND assimp export ${HUMAN_ZAE} ${CMAKE_BINARY_DIR}/data/human.glb -fglb2
  COMMAND headprep ${CMAKE_BINARY_DIR}/data/human.glb ${KOUXING_DATA_DIR}/head.glb
          ${KOUXING_DATA_DIR}/head.uncalibrated.rig.yaml
  DEPENDS headprep ${HUMAN_ZAE}
  COMMENT "Preparing the default head"
  VERBATIM)
file(GLOB KOUXING_ASSET_TABLES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/assets/*.yaml)
set(copied_tables)
foreach(table ${KOUXING_ASSET_TABLES})
  get_filename_component(name ${table} NAME)
  add_custom_command(OUTPUT ${KOUXING_DATA_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${table} ${KOUXING_DATA_DIR}/${name}
    DEPENDS ${table})
  list(APPEND copied_tables ${KOUXING_DATA_DIR}/${name})
endforeach()
# The page `kouxing serve` serves (serve/web/), with three.js beside it: npm's `three`, the version
# tests/js/package-lock.json pins (scripts/setup installs it), copied into the build and installed
# with the data, so that nothing is fetched when the page runs. Without it the page cannot load.
set(THREE_DIR ${CMAKE_SOURCE_DIR}/tests/js/node_modules/three CACHE PATH "three.js (npm) for kouxing serve's page")
# TalkingHead (npm @met4citizen/talkinghead, MIT), for the page that plays the stream on kouxing's
# avatar in a Ready Player Me armature (serve/web/talkinghead.html).
set(TALKINGHEAD_DIR ${CMAKE_SOURCE_DIR}/tests/js/node_modules/@met4citizen/talkinghead CACHE PATH "TalkingHead (npm)")
set(web_files)
# Each file FROM/PART copied to the web folder's TO/PART, as a dependency of kouxing_web.
function(kouxing_web_copy from to)
  foreach(part ${ARGN})
    add_custom_command(OUTPUT ${KOUXING_DATA_DIR}/web/${to}${part}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${from}/${part} ${KOUXING_DATA_DIR}/web/${to}${part}
      DEPENDS ${from}/${part})
    list(APPEND web_files ${KOUXING_DATA_DIR}/web/${to}${part})
  endforeach()
  set(web_files ${web_files} PARENT_SCOPE)
endfunction()
file(GLOB KOUXING_WEB_FILES RELATIVE ${CMAKE_SOURCE_DIR}/serve/web CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/serve/web/*)
kouxing_web_copy(${CMAKE_SOURCE_DIR}/serve/web "" ${KOUXING_WEB_FILES})
if(EXISTS ${THREE_DIR}/build/three.module.js)
  # what GLTFLoader needs, and what TalkingHead imports besides
  kouxing_web_copy(${THREE_DIR} three/ LICENSE build/three.module.js build/three.core.js
    examples/jsm/loaders/GLTFLoader.js examples/jsm/utils/BufferGeometryUtils.js examples/jsm/controls/OrbitControls.js
    examples/jsm/loaders/DRACOLoader.js examples/jsm/loaders/FBXLoader.js examples/jsm/libs/fflate.module.js
    examples/jsm/curves/NURBSCurve.js examples/jsm/curves/NURBSUtils.js examples/jsm/environments/RoomEnvironment.js
    examples/jsm/libs/stats.module.js)
else()
  message(STATUS "three.js not found in ${THREE_DIR} (npm ci in tests/js): kouxing serve's page will not load")
endif()
if(EXISTS ${TALKINGHEAD_DIR}/modules/talkinghead.mjs)
  kouxing_web_copy(${TALKINGHEAD_DIR} talkinghead/ LICENSE modules/talkinghead.mjs modules/dynamicbones.mjs
    modules/playback-worklet.js)
endif()
add_custom_target(kouxing_web ALL DEPENDS ${web_files})
add_custom_target(kouxing_data ALL DEPENDS ${KOUXING_DATA_DIR}/lexicon.bin ${KOUXING_DATA_DIR}/head.glb
  ${KOUXING_DATA_DIR}/head.uncalibrated.rig.yaml ${copied_tables})
# The default head's rig, calibrated to measured lips (docs/lips-measured.md) with the
# default viseme table by tools/rigcal (as `kouxing rig --calibrate` does it); the residuals go
# into the rig file and the log.
add_custom_command(OUTPUT ${KOUXING_DATA_DIR}/head.rig.yaml
  COMMAND rigcal ${KOUXING_DATA_DIR} ${KOUXING_DATA_DIR}/head.glb ${KOUXING_DATA_DIR}/head.uncalibrated.rig.yaml
          ${KOUXING_DATA_DIR}/head.rig.yaml
  DEPENDS rigcal ${KOUXING_DATA_DIR}/head.glb ${KOUXING_DATA_DIR}/head.uncalibrated.rig.yaml
          ${KOUXING_DATA_DIR}/visemes.yaml ${KOUXING_DATA_DIR}/lip_targets.yaml ${KOUXING_DATA_DIR}/durations.yaml
          ${KOUXING_DATA_DIR}/lexicon.bin
  COMMENT "Calibrating the default head's rig"
  VERBATIM)
add_custom_target(kouxing_rig ALL DEPENDS ${KOUXING_DATA_DIR}/head.rig.yaml)

include(cmake/install.cmake)

if(KOUXING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KOUXING_BUILD_BENCH AND NOT KOUXING_SANITIZE AND NOT KOUXING_FUZZ)
  add_subdirectory(bench)
endif()
if(KOUXING_FUZZ)
  add_subdirectory(fuzz)
endif()
