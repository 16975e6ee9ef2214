find_package(GTest REQUIRED)
include(GoogleTest)

# Compile options for the GoogleTest files only, not for the code they test. scripts/sanitize.sh
# gives -fno-sanitize=undefined: UBSan's checks double the time gcc takes over a test file (mostly
# the expansion of the assertion macros), while the library and the command, where the code under
# test is, keep them.
set(RRSIM_TEST_COMPILE_OPTIONS "" CACHE STRING "Compile options of the GoogleTest files only")

# rrsim_add_test(NAME SOURCES ... LIBS ...): one GoogleTest binary, its cases registered with CTest.
function(rrsim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${RRSIM_TEST_COMPILE_OPTIONS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main rrsim_warnings)
  target_compile_definitions(${name} PRIVATE
      RRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      RRSIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(geometry)
add_subdirectory(kinematics)
add_subdirectory(import)
add_subdirectory(export)
if(RRSIM_BUILD_CLI)
  add_subdirectory(cli)
endif()
add_subdirectory(install)
if(NOT RRSIM_BUILD_FUZZERS)
  add_subdirectory(fuzz)  # the fuzz targets' regressions, replayed
endif()
