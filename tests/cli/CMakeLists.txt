# Tests of the rrsim command as a user runs it, and its agreement with the independent checker.
find_program(RRSIM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(RRCHECK ${PROJECT_SOURCE_DIR}/../shared/tools/rrcheck.py)

file(GLOB sample_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/samples/*.yaml)
foreach(scene ${sample_scenes})
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME cli.check_sample.${stem} COMMAND rrsim check ${scene})
endforeach()

# The configurations the reference scenes were made from (issue 2): rrsim and rrcheck
# must agree on validity and on clearance to 1e-6 m.
set(reference_paper12 "0,0,90,25,0,-25,18,0,-18,20,-35,10")
set(reference_paper14 "0,0,90,25,0,-25,0,18,0,-18,30,0,-40,15")
set(reference_six "0,0,85,10,-8,-12,6,9,-5,-10,8,12,-6,-9,7,10,5,20,-30,10")
foreach(stem paper12 paper14 six)
  add_test(NAME cli.agrees_with_rrcheck.${stem}
           COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/agree_with_rrcheck.py
                   --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK}
                   --scene ${PROJECT_SOURCE_DIR}/samples/${stem}.yaml --q ${reference_${stem}} --expect-valid)
  add_test(NAME cli.agrees_with_rrcheck_random.${stem}
           COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/agree_with_rrcheck.py
                   --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK}
                   --scene ${PROJECT_SOURCE_DIR}/samples/${stem}.yaml --q ${reference_${stem}}
                   --perturb 40 --seed 7)
endforeach()

# Every solution `rrsim solve` writes passes the independent checker, for each method.
foreach(stem paper12 paper14 six)
  foreach(method auto newton)
    add_test(NAME cli.solve_passes_rrcheck.${stem}.${method}
             COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/solutions_pass_rrcheck.py
                     --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                     --scene ${PROJECT_SOURCE_DIR}/samples/${stem}.yaml -- --method ${method} --all)
  endforeach()
endforeach()
add_test(NAME cli.solve_passes_rrcheck.paper12.semi
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/solutions_pass_rrcheck.py
                 --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper12.yaml -- --method semi)
add_test(NAME cli.solve_passes_rrcheck.paper14.semi
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/solutions_pass_rrcheck.py
                 --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper14.yaml -- --method semi)

# The default solve of every sample, too (the loop above runs --all).
foreach(scene ${sample_scenes})
  get_filename_component(stem ${scene} NAME_WE)
  add_test(NAME cli.solve_passes_rrcheck.${stem}.default
           COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/solutions_pass_rrcheck.py
                   --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON} --scene ${scene})
endforeach()

# The bad input catalogue (tests/bad_inputs/manifest.txt): exit status, one line naming file and
# cause, no crash, output files left as they were.
add_test(NAME cli.bad_inputs
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_test.py --rrsim $<TARGET_FILE:rrsim>
                 --catalogue ${PROJECT_SOURCE_DIR}/tests/bad_inputs --samples ${PROJECT_SOURCE_DIR}/samples)
set_tests_properties(cli.bad_inputs PROPERTIES TIMEOUT 600)

# Same input, same options: byte-identical outputs (but the timing fields), any thread count.
# Labelled slow: it runs every command twice, about 3 minutes under the sanitizers, whose suite
# leaves it out (the same commands run there in the tests below); the Release suite runs it.
file(GLOB determinism_meshes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/geometry/data/meshes/*.stl)
add_test(NAME cli.determinism
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.py --rrsim $<TARGET_FILE:rrsim>
                 --samples ${PROJECT_SOURCE_DIR}/samples
                 --meshes ${determinism_meshes} ${PROJECT_SOURCE_DIR}/../shared/meshes/desk.obj)
set_tests_properties(cli.determinism PROPERTIES TIMEOUT 900 LABELS slow)

add_test(NAME cli.exit_codes
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes_test.py
                 --rrsim $<TARGET_FILE:rrsim> --samples ${PROJECT_SOURCE_DIR}/samples)
# The slow cases: `plan six --feed-check` fails to plan (exit 1) after every retry, 5 s in Release
# but 100 s under the sanitizers; labelled slow with the other variants at the end of this file.
add_test(NAME cli.exit_codes_failing_plan
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/exit_codes_test.py
                 --rrsim $<TARGET_FILE:rrsim> --samples ${PROJECT_SOURCE_DIR}/samples --slow)

# Every path `rrsim plan` writes passes the independent checker (rrcheck samples it densely:
# tens of seconds per path in Python).
foreach(stem paper12 paper14)
  add_test(NAME cli.plan_passes_rrcheck.${stem}
           COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_passes_rrcheck.py
                   --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                   --scene ${PROJECT_SOURCE_DIR}/samples/${stem}.yaml)
  set_tests_properties(cli.plan_passes_rrcheck.${stem} PROPERTIES TIMEOUT 300)
endforeach()
# The middle configurations (`--method waypoints`) too.
add_test(NAME cli.plan_passes_rrcheck.paper14_waypoints
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_passes_rrcheck.py
                 --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper14.yaml -- --method waypoints)
set_tests_properties(cli.plan_passes_rrcheck.paper14_waypoints PROPERTIES TIMEOUT 300)
# A path whose wrist holds the goal's tool rotation where the obstacles allow it.
add_test(NAME cli.plan_passes_rrcheck.paper12_hold_orientation
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_passes_rrcheck.py
                 --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper12.yaml -- --hold-orientation goal)
set_tests_properties(cli.plan_passes_rrcheck.paper12_hold_orientation PROPERTIES TIMEOUT 300)
# A path whose retraction a joint pulls first, as in the paper (the one chosen automatically).
add_test(NAME cli.plan_passes_rrcheck.paper12_pull_joint
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_passes_rrcheck.py
                 --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper12.yaml -- --pull-joint auto)
set_tests_properties(cli.plan_passes_rrcheck.paper12_pull_joint PROPERTIES TIMEOUT 300)
# A shortened path (`--shorten`): its long straight segments too.
add_test(NAME cli.plan_passes_rrcheck.paper12_shorten
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_passes_rrcheck.py
                 --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper12.yaml -- --shorten)
set_tests_properties(cli.plan_passes_rrcheck.paper12_shorten PROPERTIES TIMEOUT 300)
# A blended trajectory sampled coarsely (`--sample-period 0.1`: longer chords inside the blends).
add_test(NAME cli.plan_passes_rrcheck.paper12_coarse_samples
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_passes_rrcheck.py
                 --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper12.yaml -- --sample-period 0.1)
set_tests_properties(cli.plan_passes_rrcheck.paper12_coarse_samples PROPERTIES TIMEOUT 300)
# `--blend-clearance`: the blends of generated seed 142 keep 80% of the planned clearance by
# default, the margin alone with 0 (blend_clearance_test.py).
add_test(NAME cli.plan_blend_clearance
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/blend_clearance_test.py
                 --rrsim $<TARGET_FILE:rrsim> --scene ${CMAKE_CURRENT_SOURCE_DIR}/data/generated_142.yaml)
set_tests_properties(cli.plan_blend_clearance PROPERTIES TIMEOUT 300)
# The desk must get a path too; its goal lies beside the books, so the path may cross no wall.
add_test(NAME cli.plan_passes_rrcheck.desk
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_passes_rrcheck.py
                 --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                 --scene ${PROJECT_SOURCE_DIR}/samples/desk.yaml --events-optional)
set_tests_properties(cli.plan_passes_rrcheck.desk PROPERTIES TIMEOUT 300)
# The other samples (`six` has no path yet): a path they get passes rrcheck; without one, rrsim
# must say so (exit 1) and write nothing.
foreach(scene ${sample_scenes})
  get_filename_component(stem ${scene} NAME_WE)
  if(stem STREQUAL "paper12" OR stem STREQUAL "paper14" OR stem STREQUAL "desk")
    continue()
  endif()
  add_test(NAME cli.plan_passes_rrcheck.${stem}
           COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/path_passes_rrcheck.py
                   --rrsim $<TARGET_FILE:rrsim> --rrcheck ${RRCHECK} --python ${RRSIM_PYTHON}
                   --scene ${scene} --allow-no-path)
  set_tests_properties(cli.plan_passes_rrcheck.${stem} PROPERTIES TIMEOUT 300)
endforeach()

# Every file of Debian's assimp-testmodels is imported or refused with one line, none crashes
# or hangs (rrsim_mesh_probe, 30 s each under load, in parallel).
add_test(NAME cli.mesh_testmodels
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_testmodels.py
                 --probe $<TARGET_FILE:rrsim_mesh_probe> --models /usr/share/assimp/models --timeout 30 --all-files)
set_tests_properties(cli.mesh_testmodels PROPERTIES TIMEOUT 300)
# Randomly mutated cubes in every format (fixed seed) are imported or refused, never crash or hang.
# Labelled slow (below): under the sanitizers the mesh fuzz target does this, guided by coverage.
add_test(NAME cli.mesh_mutations
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_mutations.py
                 --probe $<TARGET_FILE:rrsim_mesh_probe> --rrsim $<TARGET_FILE:rrsim>
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper14.yaml --count 1500 --seed 31)
set_tests_properties(cli.mesh_mutations PROPERTIES TIMEOUT 300)
# The same files with every imported object modeled (model_mesh); a few models take tens of
# seconds on two loaded cores, so each file has 120 s and the test is labelled slow.
add_test(NAME cli.mesh_testmodels_model
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_testmodels.py
                 --probe $<TARGET_FILE:rrsim_mesh_probe> --models /usr/share/assimp/models --timeout 120 --model)
set_tests_properties(cli.mesh_testmodels_model PROPERTIES TIMEOUT 1200 LABELS slow)

# rrsim model on the desk mesh: the report, and the obstacle list it writes loaded into the desk
# scene by rrsim check (issue 6).
add_test(NAME cli.model_desk
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/model_desk_test.py
                 --rrsim $<TARGET_FILE:rrsim> --mesh ${PROJECT_SOURCE_DIR}/../shared/meshes/desk.obj
                 --scene ${PROJECT_SOURCE_DIR}/../shared/scenes/desk.yaml)

# rrsim export --gltf at a solution (.glb) and along a path (.gltf + .bin), read back by rrsim's
# mesh import; the refusals exit 2 with one line.
add_test(NAME cli.export_gltf
         COMMAND ${RRSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/export_gltf_test.py
                 --rrsim $<TARGET_FILE:rrsim> --probe $<TARGET_FILE:rrsim_mesh_probe>
                 --scene ${PROJECT_SOURCE_DIR}/samples/paper14.yaml)

# Labelled slow (the Release suite only, not the sanitizers' run, scripts/sanitize.sh): variants of
# the checker tests above whose time under the sanitizers is mostly rrsim's planner and Python's
# checker again, some tens of seconds each, where the planner code they drive is run under the
# sanitizers by the unit tests of the same options (tests/kinematics/path_test.cpp: the waypoints
# method, the pulling joint, shortening, a stuck pull-back with its retries and fallbacks;
# tool_orientation_hold_test.cpp) and the command itself by the paper12, paper14 and desk plan
# tests, cli.exit_codes and cli.bad_inputs.
set_property(TEST cli.plan_passes_rrcheck.six cli.plan_passes_rrcheck.paper14_waypoints
                  cli.plan_passes_rrcheck.paper12_hold_orientation cli.plan_passes_rrcheck.paper12_pull_joint
                  cli.plan_passes_rrcheck.paper12_shorten cli.agrees_with_rrcheck_random.paper12
                  cli.agrees_with_rrcheck_random.paper14 cli.agrees_with_rrcheck_random.six
                  cli.exit_codes_failing_plan cli.mesh_mutations
             APPEND PROPERTY LABELS slow)

# Under AddressSanitizer (scripts/sanitize.sh), the command-line tests run rrsim end to end, mostly
# on code the unit tests have already run with every check: they leave out stack-use-after-return
# detection, which makes them up to 2.4 times slower (the desk's plan: 58 s against 24 s). A later
# flag in ASAN_OPTIONS overrides an earlier one; binaries without ASan ignore the variable.
get_property(cli_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${cli_tests} APPEND PROPERTY ENVIRONMENT_MODIFICATION
             "ASAN_OPTIONS=string_append::detect_stack_use_after_return=0")
