cmake_minimum_required(VERSION 3.25)
project(hsm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HSM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(HSM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HSM_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(HSM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(LIBSVM REQUIRED)
find_package(LIBLINEAR REQUIRED)
find_package(Threads REQUIRED)

# The version string is `git describe`, regenerated at every build (not only at configure time).
add_custom_target(hsm_version_gen
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc
          -DFALLBACK=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GitVersion.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc
  COMMENT "hsm version from git describe")

# hsm_module(NAME SOURCES ... DEPS ...): one library target per module, hsm::NAME.
function(hsm_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(hsm_${name} STATIC ${M_SOURCES})
  add_library(hsm::${name} ALIAS hsm_${name})
  target_include_directories(hsm_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib)
  target_link_libraries(hsm_${name} PUBLIC ${M_DEPS})
endfunction()

# Every .cc in lib/hsm/<module>/ belongs to that module (core also gets the generated version).
set(L ${CMAKE_CURRENT_SOURCE_DIR}/lib/hsm)
function(hsm_sources var mod)
  file(GLOB s CONFIGURE_DEPENDS ${L}/${mod}/*.cc)
  set(${var} ${s} PARENT_SCOPE)
endfunction()
hsm_sources(S_CORE core)
hsm_module(core SOURCES ${S_CORE} ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc
  DEPS nlohmann_json::nlohmann_json yaml-cpp)
add_dependencies(hsm_core hsm_version_gen)
hsm_sources(S_GEOMETRY geometry)
hsm_module(geometry SOURCES ${S_GEOMETRY} DEPS hsm::core Eigen3::Eigen)
hsm_sources(S_GRID grid)
hsm_module(grid SOURCES ${S_GRID} DEPS hsm::geometry yaml-cpp ${OpenCV_LIBS})
hsm_sources(S_IO io)
hsm_module(io SOURCES ${S_IO} DEPS hsm::grid)
hsm_sources(S_PERCEPTION perception)
hsm_module(perception SOURCES ${S_PERCEPTION} DEPS hsm::io)
hsm_sources(S_LEARN learn)
hsm_module(learn SOURCES ${S_LEARN} DEPS hsm::core Eigen3::Eigen LIBSVM::LIBSVM LIBLINEAR::LIBLINEAR
  Threads::Threads)
hsm_sources(S_MAPPING mapping)
hsm_module(mapping SOURCES ${S_MAPPING} DEPS hsm::io hsm::learn)
hsm_sources(S_SIM sim)
hsm_module(sim SOURCES ${S_SIM} DEPS hsm::mapping)
hsm_sources(S_EVAL eval)
hsm_module(eval SOURCES ${S_EVAL} DEPS hsm::sim hsm::perception ${OpenCV_LIBS} Threads::Threads)

file(GLOB HSM_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/hsm/*.cc)
add_executable(hsm ${HSM_CMD_SOURCES})
target_link_libraries(hsm PRIVATE hsm::eval CLI11::CLI11)

if(HSM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(mod core geometry grid io perception learn mapping sim eval e2e)
    file(GLOB T_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${mod}/*.cc)
    if(T_SOURCES)
      add_executable(test_${mod} ${T_SOURCES})
      target_link_libraries(test_${mod} PRIVATE hsm::eval GTest::gtest GTest::gtest_main)
      target_include_directories(test_${mod} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
      target_compile_definitions(test_${mod} PRIVATE
        HSM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" HSM_BINARY="$<TARGET_FILE:hsm>")
      if(mod STREQUAL "e2e")
        add_dependencies(test_e2e hsm)
      endif()
      gtest_discover_tests(test_${mod} DISCOVERY_TIMEOUT 60
        PROPERTIES ENVIRONMENT "HSM_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
    endif()
  endforeach()
endif()

if(HSM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB B_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
  foreach(src ${B_SOURCES})
    get_filename_component(bname ${src} NAME_WE)
    add_executable(${bname} ${src})
    target_link_libraries(${bname} PRIVATE hsm::eval benchmark::benchmark)
  endforeach()
endif()
