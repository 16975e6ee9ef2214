// Fuzz target: scene text -> parse_scene -> the validity test of the start (or zeros), as
// `rrsim check` runs it. Contract: any input may throw rrsim::InputError; nothing else may
// escape, and nothing may crash, leak, hang or trigger undefined behaviour.

#include "fuzz_target.hpp"

#include "rrsim/import/input_error.hpp"
#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rrsim::Scene scene;
  try {
    // A folder that does not exist: relative urdf and mesh files resolve to nothing.
    scene = rrsim::parse_scene(text, "/nonexistent-rrsim-fuzz/scene.yaml");
  } catch (const rrsim::InputError&) {
    return 0;
  }
  rrsim::KinematicsWorkspace ws(scene.robot);
  const Eigen::VectorXd q = scene.start ? *scene.start : Eigen::VectorXd::Zero(scene.robot.dof());
  (void)rrsim::check_configuration(scene, ws, q, {.require_goal = false, .require_passages = false});
  return 0;
}
