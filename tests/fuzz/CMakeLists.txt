# Fuzz targets (one entry function LLVMFuzzerTestOneInput per file, README.md here):
# - RRSIM_BUILD_FUZZERS (scripts/fuzz.sh, clang): libFuzzer executables fuzz_<target>;
# - otherwise (the normal build): replay_<target> runs the same function over the crashes kept in
#   regressions/<target>/ and over the seed inputs, as a CTest test.
set(fuzz_targets scene urdf mesh)
set(fuzz_libs_scene rrsim::import)
set(fuzz_libs_urdf rrsim::import)
set(fuzz_libs_mesh rrsim::import)
set(fuzz_seeds_scene ${PROJECT_SOURCE_DIR}/samples ${PROJECT_SOURCE_DIR}/tests/import/data/scenes
                     ${PROJECT_SOURCE_DIR}/tests/bad_inputs)
set(fuzz_seeds_urdf ${PROJECT_SOURCE_DIR}/tests/import/data/urdf ${CMAKE_CURRENT_SOURCE_DIR}/seeds/urdf
                    ${PROJECT_SOURCE_DIR}/tests/bad_inputs/robots)
set(fuzz_seeds_mesh ${PROJECT_SOURCE_DIR}/tests/bad_inputs/meshes ${PROJECT_SOURCE_DIR}/tests/import/data/scenes/meshes
                    ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh)

foreach(target ${fuzz_targets})
  if(RRSIM_BUILD_FUZZERS)
    add_executable(fuzz_${target} ${target}_fuzz.cpp)
    target_link_libraries(fuzz_${target} PRIVATE ${fuzz_libs_${target}})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(replay_${target} ${target}_fuzz.cpp replay_main.cpp)
    target_link_libraries(replay_${target} PRIVATE ${fuzz_libs_${target}} rrsim_warnings)
    add_test(NAME fuzz.replay.${target}
             COMMAND replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target} ${fuzz_seeds_${target}})
  endif()
endforeach()

# For scripts/fuzz.sh: which folders seed each target's corpus.
if(RRSIM_BUILD_FUZZERS)
  file(REMOVE ${CMAKE_BINARY_DIR}/fuzz_seeds.txt.new)
  foreach(target ${fuzz_targets})
    string(REPLACE ";" " " seeds "${fuzz_seeds_${target}}")
    file(APPEND ${CMAKE_BINARY_DIR}/fuzz_seeds.txt.new "${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target} ${seeds}\n")
  endforeach()
  file(RENAME ${CMAKE_BINARY_DIR}/fuzz_seeds.txt.new ${CMAKE_BINARY_DIR}/fuzz_seeds.txt)
endif()
