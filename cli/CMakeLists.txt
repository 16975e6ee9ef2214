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
target_link_libraries(rrsim PRIVATE rrsim::import rrsim::export CLI11::CLI11 rrsim_warnings)
target_link_libraries(rrsim PRIVATE nlohmann_json::nlohmann_json)  # rrsim model --json
install(TARGETS rrsim EXPORT rrsimTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
