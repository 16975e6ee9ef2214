// Fuzz target: URDF text -> parse_urdf -> forward kinematics of the zero configuration.
// Contract: any input may throw rrsim::InputError; nothing else may escape, and nothing may
// crash, leak, hang or trigger undefined behaviour.

#include "fuzz_target.hpp"

#include "rrsim/import/input_error.hpp"
#include "rrsim/import/urdf_import.hpp"
#include "rrsim/kinematics/forward_kinematics.hpp"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  rrsim::Chain chain;
  try {
    chain = rrsim::parse_urdf(xml, "fuzz.urdf");
  } catch (const rrsim::InputError&) {
    return 0;
  }
  rrsim::KinematicsWorkspace ws(chain);
  rrsim::forward_kinematics(chain, ws, Eigen::VectorXd::Zero(chain.dof()));
  return 0;
}
