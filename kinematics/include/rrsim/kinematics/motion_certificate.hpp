#pragma once
/// @file
/// A faster proof that a straight joint-space motion q(t) = qa + t (qb - qa), t in [0, 1], is
/// valid (spec sections 1 and 4, without the goal-pose and passage conditions): conservative
/// advancement per pair instead of one sampling step for the whole robot.
///
/// Link L (0..n) moves at most  rate_L |dt|,  rate_L = sum_{j <= L} |qb_j - qa_j| lever_jL,
/// lever_jL = l_j + ... + l_L + radius (the farthest a point of link L can be from joint j's
/// axis). Each pair -- a link and an obstacle, or two non-adjacent links -- is measured at some
/// t and next at t + budget / rate, the rate being the link's (for two links i < j, the rate of
/// j relative to i, by the joints i + 1 .. j alone, the levers measured from them), the budget
/// the pair's clearance above its bound (the obstacle margin plus MotionOptions::clearance, or 0 between links). So between
/// two measurements of a pair it cannot lose more than its clearance above the bound: the pair
/// stays valid throughout, a proof for every t, not only the samples. A moving pair that comes
/// within max_move / 10 of its bound is not proven (the motion is refused; the steps would
/// vanish). Both ends get the whole validity test (joint limits too; the box of limits is
/// convex, so the motion between two ends within them stays within them).
/// Scenes with mesh obstacles checked against the meshes themselves use check_motion().

#include "rrsim/kinematics/path_validity.hpp"

#include <vector>

namespace rrsim {

/// Adds the check of one more part of a motion to `total` (begun as a MotionCheck with infinite
/// clearances): valid while every part is, the least clearances, the configurations measured.
/// The first failing part's t and problem are kept.
void add_check(MotionCheck& total, const MotionCheck& part);

/// What certify_path() found: the check over the whole polyline, the segment (k: path[k] ->
/// path[k + 1]) on which the first failure lies, invalid_t being within that segment, and the one
/// on which the least clearance was measured (at its min_clearance_t).
struct PathCertificate {
  MotionCheck check;
  std::size_t segment = 0;
  std::size_t min_segment = 0;
};

/// Proves or refutes the motion along the polyline path[0] -> path[1] -> ... (at least two
/// waypoints) as below, the pairs carried across the waypoints: a pair is measured again only when
/// the motion since its last measurement, on whichever segments, may have used up its clearance
/// above the bound (each segment moving it at that segment's rate). The whole validity test at the
/// two ends, the joint limits at each waypoint between. So a densely sampled curve costs about what
/// one straight motion of its length does, not one proof per sample.
PathCertificate certify_path(const Scene& scene, KinematicsWorkspace& ws, const std::vector<Eigen::VectorXd>& path,
                             const MotionOptions& options = {});

/// Proves or refutes the motion qa -> qb (radians) as above; `samples` counts the configurations
/// at which FK ran, min_clearance is the smallest obstacle clearance measured. Stops at the first
/// pair found below its bound (invalid_t is that t).
MotionCheck certify_motion(const Scene& scene, KinematicsWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& qa,
                           const Eigen::Ref<const Eigen::VectorXd>& qb, const MotionOptions& options = {});

}  // namespace rrsim
