find_package(CLI11 REQUIRED)

add_executable(rrsim
  main.cpp
  check_command.cpp
  export_command.cpp
  solve_command.cpp
  plan_command.cpp
  render_command.cpp
  configuration_argument.cpp
  output_file.cpp
  timeout_option.cpp
  model_command.cpp)
# CLI11 2.1 is header-only and emits its whole parser and help formatter (virtual classes whose
# every member is inline) in each file that includes it: 17 s of compiling per file under the
# sanitizers, 6 s in Release. The command's files are compiled as one, so it is paid once.
set_target_properties(rrsim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(rrsim PRIVATE rrsim::import rrsim::export CLI11::CLI11 rrsim_warnings)
target_link_libraries(rrsim PRIVATE nlohmann_json::nlohmann_json)  # rrsim model --json
install(TARGETS rrsim EXPORT rrsimTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
