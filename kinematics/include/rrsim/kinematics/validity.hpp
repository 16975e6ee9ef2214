#pragma once
/// @file
/// The validity test of a configuration (spec section 1): joint limits, clearance of
/// every link capsule to every obstacle, self-clearance of non-adjacent links, goal
/// pose, declared passages. One function decides; every solver's candidate goes through it.

#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/scene.hpp"

#include <string>
#include <vector>

namespace rrsim {

/// The tightest link of one obstacle.
struct ObstacleClearance {
  std::size_t obstacle = 0;
  double clearance = 0.0;  ///< signed: capsule-to-solid distance, metres
  int link = 0;            ///< the link attaining it
  double t = 0.0;          ///< where along that link, in [0, 1]
};

/// Whether a declared passage holds: where link's axis crosses the wall's mid-plane.
struct PassageCheck {
  Passage passage;
  bool crosses = false;       ///< the link's axis crosses the mid-plane
  bool inside = false;        ///< the crossing point lies inside one of the wall's openings
  bool forward = false;       ///< J_M on the base's side of the wall, J_(M+1) beyond it
  Eigen::Vector2d at = Eigen::Vector2d::Zero();  ///< crossing in wall coordinates (u, v)
};

/// All the findings of the validity test.
struct ValidityReport {
  bool valid = false;
  std::vector<int> joints_out_of_limits;       ///< 0-based joint indices
  std::vector<ObstacleClearance> obstacles;    ///< one per scene obstacle
  double min_clearance = 0.0;                  ///< min over obstacles (+inf when none)
  int min_clearance_obstacle = -1;             ///< index of the obstacle, -1 when none
  double self_clearance = 0.0;                 ///< min over non-adjacent link pairs (+inf when none)
  int self_pair_first = -1, self_pair_second = -1;
  double position_error = 0.0;                 ///< metres, 0 without a goal
  double orientation_error = 0.0;              ///< radians, 0 without a goal rotation
  std::vector<PassageCheck> passages;
  std::vector<ObstacleClearance> meshes;       ///< one per mesh obstacle, against the mesh itself (obstacle = mesh index)
  double mesh_clearance = 0.0;                 ///< min over the meshes themselves (+inf when none)
  std::vector<std::string> problems;           ///< one line per violated condition
};

/// Options of the validity test.
struct ValidityOptions {
  bool require_goal = true;      ///< false along a path: the goal-pose condition is dropped
  bool require_passages = true;  ///< false along a path: the arm leaves its openings on the way
  double limit_slack = 1e-9; ///< radians allowed beyond a joint limit (round-off)
  bool meshes = true;            ///< false: a mesh's (conservative) primitives stand for it, as in a search; final checks keep it
};

/// Runs the whole validity test of `q` (radians) against `scene`; fills `ws` by FK.
ValidityReport check_configuration(const Scene& scene, KinematicsWorkspace& ws,
                                   const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const ValidityOptions& options = {});

/// Rotation angle of R_a^T R_b, radians in [0, pi].
double rotation_angle_between(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace rrsim
