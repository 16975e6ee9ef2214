#pragma once
/// @file
/// The `rrsim-solutions/1` document (spec section 3) of an IK result, and its readable summary.

#include "rrsim/kinematics/ik_solver.hpp"

#include <string>

namespace rrsim {

/// JSON text of the solutions: q in radians with a q_deg twin, errors, clearance, passages,
/// branch, iterations; stats with solve_us, iterations, method and the joint plan.
std::string solutions_json(const Scene& scene, const IkResult& result);

/// A few lines for people: how many solutions, the best one's errors and clearance, the time.
std::string solutions_summary(const Scene& scene, const IkResult& result);

}  // namespace rrsim
