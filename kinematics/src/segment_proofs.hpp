#pragma once
/// @file
/// The motion proofs a planner has made (certify_motion(), motion_certificate.hpp), kept so that
/// the final check of a path does not prove the very same motion twice: a proof is handed out
/// again only for exactly the same call -- the same two configurations bit for bit, in the same
/// order, and options under which certify_motion() runs the same check (the same max_move and
/// clearance, and the mesh obstacles checked or not alike). certify_motion() is deterministic, so that proof
/// is the one the final check would make. Private to the kinematics layer.

#include "rrsim/kinematics/motion_certificate.hpp"

#include <vector>

namespace rrsim::detail {

/// Valid motion proofs, by their exact arguments.
class SegmentProofs {
 public:
  /// certify_motion(scene, ws, qa, qb, options); kept when valid.
  MotionCheck certify(const Scene& scene, KinematicsWorkspace& ws, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                      const MotionOptions& options) {
    MotionCheck check = certify_motion(scene, ws, qa, qb, options);
    if (check.valid) proofs_.push_back({qa, qb, options, check});
    return check;
  }

  /// The kept proof of exactly certify_motion(scene, ., qa, qb, options), or null.
  const MotionCheck* find(const Scene& scene, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                          const MotionOptions& options) const {
    for (auto it = proofs_.rbegin(); it != proofs_.rend(); ++it) {
      if (same_check(scene, it->options, options) && it->qa.size() == qa.size() && it->qb.size() == qb.size() &&
          it->qa == qa && it->qb == qb) {
        return &it->check;
      }
    }
    return nullptr;
  }

 private:
  struct Proof {
    Eigen::VectorXd qa, qb;
    MotionOptions options;
    MotionCheck check;
  };

  /// Whether certify_motion() runs the same check under both: it reads max_move, and `meshes`
  /// only for a scene with mesh obstacles (then check_motion() decides instead).
  static bool same_check(const Scene& scene, const MotionOptions& a, const MotionOptions& b) {
    static_assert(sizeof(MotionOptions) == 3 * sizeof(double), "same_check() must compare every field of MotionOptions");
    const bool meshes_a = a.meshes && !scene.meshes.empty();
    const bool meshes_b = b.meshes && !scene.meshes.empty();
    return a.max_move == b.max_move && meshes_a == meshes_b && a.clearance == b.clearance;
  }

  std::vector<Proof> proofs_;
};

}  // namespace rrsim::detail
