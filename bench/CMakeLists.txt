find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)

add_executable(rrsim_bench_foundation foundation_bench.cpp)
target_link_libraries(rrsim_bench_foundation PRIVATE rrsim::import benchmark::benchmark rrsim_warnings)
target_compile_definitions(rrsim_bench_foundation PRIVATE RRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Peers of the benchmarks: orocos KDL's LMA and NR_JL on rrsim chains (kdl_peer.hpp), reused by
# the benchmark programs; rrsim_kdl_peer_check checks the adapter and prints KDL's numbers.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_library(rrsim_bench_peers STATIC kdl_peer.cpp)
  target_include_directories(rrsim_bench_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(rrsim_bench_peers PUBLIC rrsim::kinematics PRIVATE ${orocos_kdl_LIBRARIES} rrsim_warnings)

  add_executable(rrsim_kdl_peer_check kdl_peer_check.cpp)
  target_link_libraries(rrsim_kdl_peer_check PRIVATE rrsim_bench_peers rrsim::import rrsim_warnings)
  target_compile_definitions(rrsim_kdl_peer_check PRIVATE RRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "orocos KDL not found (liborocos-kdl-dev): the KDL peers of the benchmarks are left out")
endif()

# The inverse-kinematics benchmark of issue 3 (plain main, prints tables): rrsim against the Newton
# baseline, Newton with random restarts and, when KDL is found, KDL's LMA and NR_JL on pose-only goals.
add_executable(rrsim_bench_ik ik_bench.cpp bench_stats.cpp)
target_link_libraries(rrsim_bench_ik PRIVATE rrsim::import CLI11::CLI11 rrsim_warnings)
target_compile_definitions(rrsim_bench_ik PRIVATE RRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(orocos_kdl_FOUND)
  target_link_libraries(rrsim_bench_ik PRIVATE rrsim_bench_peers)
  target_compile_definitions(rrsim_bench_ik PRIVATE RRSIM_HAVE_KDL=1)
endif()

# The path-planning benchmark of issue 4 (plain main, prints tables): rrsim's pull-back and
# waypoints planners against OMPL's RRTConnect and PRM (ompl_peer.hpp) with rrsim's validity test.
find_package(ompl QUIET)
if(ompl_FOUND)
  # OMPL_LIBRARIES also names the development files of Boost and ODE that libompl.so was built
  # with; libompl.so brings their shared libraries itself, so only the files present are linked.
  set(rrsim_ompl_libraries "")
  foreach(library IN LISTS OMPL_LIBRARIES)
    if(EXISTS "${library}")
      list(APPEND rrsim_ompl_libraries "${library}")
    endif()
  endforeach()
  add_executable(rrsim_bench_plan plan_bench.cpp ompl_peer.cpp bench_stats.cpp)
  target_include_directories(rrsim_bench_plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(rrsim_bench_plan PRIVATE rrsim::import rrsim::export CLI11::CLI11 ${rrsim_ompl_libraries} rrsim_warnings)
  target_compile_definitions(rrsim_bench_plan PRIVATE RRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "OMPL not found (libompl-dev): rrsim_bench_plan is left out")
endif()

# The mesh-modeling benchmark of issue 6 (plain main, prints a table): the desk modeled (target
# under 100 ms) and meshes of 200,000 triangles tessellated from the desk and a plate (under 1 s).
add_executable(rrsim_bench_mesh mesh_bench.cpp bench_stats.cpp)
target_link_libraries(rrsim_bench_mesh PRIVATE rrsim::import CLI11::CLI11 rrsim_warnings)
target_compile_definitions(rrsim_bench_mesh PRIVATE RRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
