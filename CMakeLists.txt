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
option(HSM_FUZZ "Build the libFuzzer targets of fuzz/ (Clang; ASan + UBSan), scripts/fuzz.sh" OFF)
option(HSM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HSM_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(HSM_FAST_BUILD "A shared precompiled header and unity builds of the command line and the
tests (off: every file compiles on its own, which also checks that each includes what it uses)"
       ON)

add_compile_options(-Wall -Wextra)
if(HSM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HSM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HSM_FUZZ needs Clang (CXX=clang++): libFuzzer is Clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
# OpenCV for image processing, drawing and HOG only: PNG files go through libpng (core/png.h),
# because OpenCV's image codecs load some 130 shared libraries at every start of hsm.
find_package(OpenCV REQUIRED COMPONENTS core imgproc objdetect)
find_package(PNG REQUIRED)
# zlib (libpng's own) deflates the binary documents (core/binary_json.h: maps.hsmb).
find_package(ZLIB REQUIRED)
find_package(LIBSVM REQUIRED)
find_package(LIBLINEAR REQUIRED)
find_package(Threads REQUIRED)
# PCL for plane segmentation and VFH only (perception/plugin/pcl_plugin.cc, the one file that
# includes it, built into libhsm_pcl.so below): its segmentation and features modules, which need
# neither VTK nor PCL's own I/O (PCD files are read by io/pcd.cc), found without PCL's CMake
# config (cmake/FindPCLPlanes.cmake says why).
find_package(PCLPlanes REQUIRED)

# The version string is `git describe`, regenerated at every build (not only at configure time).
add_custom_target(hsm_version_gen
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc
          -DFALLBACK=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GitVersion.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc
  COMMENT "hsm version from git describe")

# The modules, lowest first: a module may use only the modules before it (docs/architecture.md).
# Each links the one below it, so no target can reach a module above it, and the test
# `layers` (scripts/check_layers.py) checks every #include of lib/, apps/ and tests/ against
# this order.
set(HSM_LAYERS core geometry grid io perception learn mapping planning sim viz eval pipeline)
# External libraries per module (PUBLIC: a module's headers may expose them).
set(HSM_DEPS_core nlohmann_json::nlohmann_json yaml-cpp PNG::PNG ZLIB::ZLIB ${CMAKE_DL_LIBS})
set(HSM_DEPS_geometry Eigen3::Eigen)
set(HSM_DEPS_io opencv_core opencv_imgproc)
set(HSM_DEPS_perception opencv_imgproc)
set(HSM_DEPS_learn LIBSVM::LIBSVM LIBLINEAR::LIBLINEAR Threads::Threads)
set(HSM_DEPS_sim opencv_imgproc)
set(HSM_DEPS_viz opencv_imgproc)

# Build speed (docs/architecture.md, "Building"): the headers nearly every file includes
# (the standard library, nlohmann-json, Eigen, OpenCV's core) are precompiled once, in hsm_pch,
# and every library and test target reuses that precompiled header.
if(HSM_FAST_BUILD)
  add_library(hsm_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/cmake/pch.cc)
  target_link_libraries(hsm_pch PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core)
  target_precompile_headers(hsm_pch PRIVATE
    <algorithm> <cmath> <cstdint> <functional> <map> <memory> <optional> <set> <sstream>
    <string> <string_view> <utility> <vector>
    <nlohmann/json.hpp> <Eigen/Core> <opencv2/core.hpp>)
endif()
# hsm_speed_up(TARGET [UNITY]): the shared precompiled header, and with UNITY a unity build (the
# target's files compiled a few at a time, so the headers they share are parsed once per batch).
function(hsm_speed_up target)
  if(HSM_FAST_BUILD)
    target_precompile_headers(${target} REUSE_FROM hsm_pch)
    if("UNITY" IN_LIST ARGN)
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
    endif()
  endif()
endfunction()

# One static library per module, hsm::NAME, from every .cc in lib/hsm/NAME/ (core also gets the
# generated version).
set(L ${CMAKE_CURRENT_SOURCE_DIR}/lib/hsm)
set(below "")
foreach(mod ${HSM_LAYERS})
  file(GLOB sources CONFIGURE_DEPENDS ${L}/${mod}/*.cc)
  if(mod STREQUAL "core")
    list(APPEND sources ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cc)
  endif()
  add_library(hsm_${mod} STATIC ${sources})
  add_library(hsm::${mod} ALIAS hsm_${mod})
  target_include_directories(hsm_${mod} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib)
  target_link_libraries(hsm_${mod} PUBLIC ${below} ${HSM_DEPS_${mod}})
  hsm_speed_up(hsm_${mod})
  set(below hsm::${mod})
endforeach()
add_dependencies(hsm_core hsm_version_gen)

# libhsm_hog.so: OpenCV's HOG descriptor (objdetect, which brings its DNN module and protobuf),
# loaded by perception/hog_descriptor.cc only when HOG features are computed, so that no other
# command pays for it at start-up. Built beside the executables, where the loader looks.
add_library(hsm_hog MODULE ${L}/perception/plugin/hog_opencv.cc)
target_link_libraries(hsm_hog PRIVATE opencv_objdetect)
set_target_properties(hsm_hog PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                                         CXX_VISIBILITY_PRESET hidden)
add_dependencies(hsm_perception hsm_hog)
# libhsm_pcl.so: PCL's plane segmentation and VFH, loaded by perception/planes.cc and vfh.cc only
# when planes are segmented or VFH computed (PCL's libraries cost some 50 ms and 35 MB at every
# start of a program linking them).
add_library(hsm_pcl MODULE ${L}/perception/plugin/pcl_plugin.cc)
target_link_libraries(hsm_pcl PRIVATE PCL::planes Eigen3::Eigen)
# PCL's libraries free the Eigen-aligned buffers this plugin gets from them (and the reverse):
# both sides must agree that glibc's malloc is aligned. Eigen assumes it is, except under
# AddressSanitizer, which would make a sanitised plugin free PCL's buffers as its own.
target_compile_definitions(hsm_pcl PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
set_target_properties(hsm_pcl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                                         CXX_VISIBILITY_PRESET hidden)
add_dependencies(hsm_perception hsm_pcl)

# libhsm_mesh.so: meshes read by assimp, loaded by io/mesh.cc only when a mesh is read (assimp
# and its codecs would otherwise load at every start).
find_library(ASSIMP_LIBRARY NAMES assimp REQUIRED)
find_path(ASSIMP_INCLUDE_DIR NAMES assimp/Importer.hpp REQUIRED)
add_library(hsm_mesh MODULE ${L}/io/plugin/mesh_assimp.cc)
target_include_directories(hsm_mesh PRIVATE ${ASSIMP_INCLUDE_DIR})
target_link_libraries(hsm_mesh PRIVATE ${ASSIMP_LIBRARY})
set_target_properties(hsm_mesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                                          CXX_VISIBILITY_PRESET hidden)
add_dependencies(hsm_io hsm_mesh)

# libhsm_rosbag.so: ROS 1 bags read by Debian's rosbag_storage (librosbag-dev) and the
# sensor_msgs and tf2_msgs message headers (libsensor-msgs-dev, libtf2-msgs-dev), loaded by io/rosbag.cc only when a bag is read
# (rosbag, boost and the ROS serialisation libraries would otherwise load at every start). Found
# without the packages' CMake configs: Debian's chain into ament/catkin scripts that need Python
# modules of a ROS installation. rosbag's headers include pluginlib's, which Debian installs in
# ROS 2's nested layout (/usr/include/<package>/<package>/...). hsm_rosbag_deps is for the plugin
# and the tests' bag writer; libhsm_io never links it.
find_path(ROSBAG_INCLUDE_DIR NAMES rosbag/bag.h REQUIRED)
find_path(SENSOR_MSGS_INCLUDE_DIR NAMES sensor_msgs/Image.h REQUIRED)
find_path(TF2_MSGS_INCLUDE_DIR NAMES tf2_msgs/TFMessage.h REQUIRED)
add_library(hsm_rosbag_deps INTERFACE)
foreach(header pluginlib/class_loader.hpp class_loader/multi_library_class_loader.hpp
       rcpputils/shared_library.hpp rcutils/shared_library.h
       ament_index_cpp/get_package_prefix.hpp)
  string(REGEX REPLACE "/.*" "" nested ${header})
  find_path(ROSBAG_NESTED_${nested} NAMES ${header} PATH_SUFFIXES ${nested} REQUIRED)
  target_include_directories(hsm_rosbag_deps SYSTEM INTERFACE ${ROSBAG_NESTED_${nested}})
endforeach()
target_include_directories(hsm_rosbag_deps SYSTEM INTERFACE ${ROSBAG_INCLUDE_DIR}
                                                            ${SENSOR_MSGS_INCLUDE_DIR}
                                                            ${TF2_MSGS_INCLUDE_DIR})
foreach(lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(ROSBAG_LIB_${lib} NAMES ${lib} REQUIRED)
  target_link_libraries(hsm_rosbag_deps INTERFACE ${ROSBAG_LIB_${lib}})
endforeach()
add_library(hsm_rosbag MODULE ${L}/io/plugin/rosbag_ros.cc)
target_include_directories(hsm_rosbag PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/lib)
target_link_libraries(hsm_rosbag PRIVATE hsm_rosbag_deps)
# C++17: the ROS 1 message headers use std::allocator<void>::rebind, which C++20 removed.
set_target_properties(hsm_rosbag PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                                            CXX_VISIBILITY_PRESET hidden CXX_STANDARD 17)
add_dependencies(hsm_io hsm_rosbag)

file(GLOB HSM_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/hsm/*.cc)
add_executable(hsm ${HSM_CMD_SOURCES})
target_link_libraries(hsm PRIVATE hsm::pipeline CLI11::CLI11)
if(HSM_FAST_BUILD)
  # CLI11 is header-only and the heaviest header here (~5 s a file): one batch for all commands.
  set_target_properties(hsm PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
endif()

if(HSM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME layers COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers.py
           ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME layers_self_test
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers.py --self-test)
  # README.md and docs/ against the tree: links, anchors, code paths, the README's length.
  add_test(NAME docs COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_docs.py
           ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME docs_self_test
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_docs.py --self-test)
  # The tests' ROS bag writer: rosbag and the ROS message headers, which need C++17.
  add_library(hsm_test_bag_writer STATIC ${CMAKE_CURRENT_SOURCE_DIR}/tests/common/bag_writer.cc)
  target_include_directories(hsm_test_bag_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(hsm_test_bag_writer PUBLIC opencv_core PRIVATE hsm_rosbag_deps)
  set_target_properties(hsm_test_bag_writer PROPERTIES CXX_STANDARD 17)
  # One test binary per module, linking only that module (and those below it); test code is
  # compiled at -O1 (the libraries it tests keep the build type's optimisation).
  foreach(mod ${HSM_LAYERS} e2e)
    file(GLOB T_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${mod}/*.cc)
    if(T_SOURCES)
      add_executable(test_${mod} ${T_SOURCES})
      if(mod STREQUAL "e2e")
        # The end-to-end tests run the binary; they write their inputs with the library.
        target_link_libraries(test_${mod} PRIVATE hsm::pipeline GTest::gtest GTest::gtest_main)
      else()
        target_link_libraries(test_${mod} PRIVATE hsm::${mod} GTest::gtest GTest::gtest_main)
      endif()
      if(NOT HSM_SANITIZE AND NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
        target_compile_options(test_${mod} PRIVATE -O1)
      endif()
      hsm_speed_up(test_${mod} UNITY)
      target_include_directories(test_${mod} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
      target_compile_definitions(test_${mod} PRIVATE
        HSM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" HSM_BINARY="$<TARGET_FILE:hsm>")
      if(mod STREQUAL "e2e")
        add_dependencies(test_e2e hsm)
      endif()
      if(mod STREQUAL "io" OR mod STREQUAL "e2e")
        # The bag tests write their bags with rosbag itself (tests/common/bag_writer.h).
        target_link_libraries(test_${mod} PRIVATE hsm_test_bag_writer)
      endif()
      if(mod STREQUAL "io")
        # The PNG codec's test compares it with OpenCV's image codecs.
        find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
        target_link_libraries(test_io PRIVATE opencv_imgcodecs)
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
    target_link_libraries(${bname} PRIVATE hsm::pipeline benchmark::benchmark)
  endforeach()
endif()

# libFuzzer targets (HSM_FUZZ): fuzz/<name>_fuzz.cc -> fuzz_<name>; `fuzz_all` builds them all.
if(HSM_FUZZ)
  add_custom_target(fuzz_all)
  file(GLOB F_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzz.cc)
  foreach(src ${F_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "_fuzz$" "" name ${name})
    add_executable(fuzz_${name} EXCLUDE_FROM_ALL ${src})
    target_link_libraries(fuzz_${name} PRIVATE hsm_eval)  # every reader, up to the figures files
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_all fuzz_${name})
  endforeach()
endif()
