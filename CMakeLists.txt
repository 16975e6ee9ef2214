cmake_minimum_required(VERSION 3.22)
project(rrsim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Semi-analytic simulator for redundant robots threading obstacles")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RRSIM_BUILD_TESTS "Build the unit and integration tests" ON)
option(RRSIM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(RRSIM_BUILD_CLI "Build the rrsim command" ON)
option(RRSIM_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz.sh)" OFF)

# Each target's files are compiled in batches of six (a unity build): Eigen, CGAL and GoogleTest
# are parsed, and their templates instantiated and code-generated, once per batch rather than once
# per file, which takes about 30% off the build's compiling. -DCMAKE_UNITY_BUILD=OFF compiles file
# by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 6)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/rrsim_layer.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(TinyXML2 QUIET)

# Warnings for our own targets only.
add_library(rrsim_warnings INTERFACE)
target_compile_options(rrsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 warns of overlapping memcpy inside std::string's operator+ where it inlines a chain of
# them (a false positive, GCC bug 105329); the unity batches inline more of the messages' chains.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(rrsim_warnings INTERFACE -Wno-restrict)
endif()

# One target per layer, linked in the order of the data flow (DESIGN.md).
add_subdirectory(geometry)
add_subdirectory(kinematics)
add_subdirectory(import)
add_subdirectory(export)

if(RRSIM_BUILD_CLI)
  add_subdirectory(cli)
endif()

if(RRSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RRSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(RRSIM_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz ${CMAKE_BINARY_DIR}/fuzz)
endif()

# Package export: find_package(rrsim) from an installed prefix.
install(EXPORT rrsimTargets
        FILE rrsimTargets.cmake
        NAMESPACE rrsim::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rrsim)
configure_package_config_file(cmake/rrsimConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/rrsimConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rrsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rrsimConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rrsimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rrsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rrsim)
