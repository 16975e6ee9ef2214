#pragma once
/// @file
/// Random feasible scenes for tests and benchmarks: a random snake-like robot, a random
/// configuration of it, and walls with holes and gaps threaded by its links, balls and
/// pillars beside it, all placed around that configuration so that it is a valid solution.
///
/// Recipe of one attempt (uniform draws unless said otherwise; lengths in metres):
/// - Robot: n joints in [min_joints, max_joints]; composition R, then n - 4 bending joints
///   alternating P, P', P, ... (with extra_revolute_probability one of them from J4 on is an
///   R instead, the alternation continuing past it), then the wrist R P R. Links: L0 in
///   [0.15, 0.25], L1..L(n-3) in [0.08, 0.2], L(n-2) and L(n-1) in [0.04, 0.06], the tool Ln
///   in [0.08, 0.12]; radius in [0.015, 0.02]; limits [-170, 170] deg; base at the origin.
/// - q_made_from: every joint in [-35, 35] deg except J3 (the first P', which bends the arm
///   forward from the vertical L0 - L2) in [60, 100] deg; rejected when non-adjacent links come
///   closer than self_clearance.
/// - Walls: a count in [min_walls, max_walls], each threaded by its own link among L4..L(n-3),
///   at least min_link_spacing apart along the chain. Hole or gap (hole_probability), thick or
///   thin (thick_probability; thin when the link is too short for a thick wall; declared as
///   `model: thick | thin`, which always agrees with is_thick() for `auto`). Free play p = opening radius (half width) - link radius in
///   [0.01, 0.03]; thickness in [0.006, min(0.02, 1.8 p)] for thin walls and in
///   [2.2 p, min(0.09, l cos 15deg - 2 r - 0.01)] for thick ones (l the threaded link's length),
///   so both joints of the threaded link stay 5 mm clear of the faces. Normal: the link's axis
///   tilted by an angle in [0, 15 deg] (less for a thick wall, so that the link keeps clear of
///   the opening's sides) about a random perpendicular axis; `up` the projected world z (world
///   x for a near-vertical normal) turned about the normal by an angle in [-90, 90] deg; size
///   [0.8, 1.2] x [0.8, 1.2]. The mid-plane cuts the link at a fraction in [0.3, 0.7] of its
///   length (narrower when the thickness requires); the opening's centre is within 3 mm of that
///   crossing (a gap's wall is also shifted by up to 0.1 m along its slot). Rejected when it
///   keeps less than 1 mm from any link, or comes within 1 cm of another wall (as solid boxes).
/// - Balls and pillars: a count in [0, max_round_obstacles], half of each kind on average,
///   beside a random link L1..Ln at a point in [0.2, 0.8] of its length, on a random side,
///   with a clearance in [0.01, 0.05] to that link and at least 0.01 to every link, wall and
///   each other. Ball radius in [0.02, 0.06]; pillar radius in [0.01, 0.03], length [0.5, 1.2],
///   its axis perpendicular to the side it is offset to. Up to 20 placements each; one that
///   does not fit is left out.
/// - Drawn lengths are rounded to 0.1 mm, wall sizes and ball and pillar dimensions to 1 mm,
///   the angles of q_made_from to 0.01 deg, so that files and configurations read well.
/// - Goal: the tool pose of q_made_from (position and rotation); passages: the threaded links.
/// - Start: the first of a fixed list of candidates (zeros, J3 = -90 deg, J1 = +-90 deg with
///   J3 = 90 deg, ...) that keeps 5 mm from every obstacle and has no self-collision, then the
///   first that keeps 0 m; none: no start.
/// The attempt is kept when q_made_from passes check_configuration() in the finished scene
/// (margin 0) and, with require_start, a start was found; otherwise the next attempt draws
/// everything again from the same random stream.

#include "rrsim/kinematics/scene.hpp"

#include <cstdint>

namespace rrsim {

/// Ranges and probabilities of generate_feasible_scene(); lengths in metres.
struct GeneratorOptions {
  int min_joints = 10;                      ///< at least 8
  int max_joints = 24;                      ///< at most 64
  int min_walls = 1;                        ///< threaded walls, at least 0
  int max_walls = 3;
  int min_link_spacing = 3;                 ///< between the links of two walls
  int max_round_obstacles = 2;              ///< balls and pillars: 0 to this many
  double extra_revolute_probability = 0.2;  ///< chance of one extra R among the bending joints
  double hole_probability = 0.5;            ///< a wall's opening is a hole, else a gap
  double thick_probability = 0.5;           ///< a wall is thick, else thin
  double self_clearance = 0.005;            ///< least distance between non-adjacent link capsules
  bool require_start = true;                ///< reject attempts with no collision-free start
  int max_attempts = 500;                   ///< after that the generator throws
};

/// A generated scene and the configuration it was built around.
struct GeneratedScene {
  Scene scene;                  ///< goal = tool pose of q_made_from; start empty when none was found
  Eigen::VectorXd q_made_from;  ///< radians; valid in `scene` (check_configuration, margin 0)
  int attempts = 0;             ///< attempts drawn, the kept one included
};

/// Generates a feasible scene from `seed` alone (std::mt19937_64, no other state): the same
/// seed and options give the same scene on every run. Throws std::invalid_argument for
/// inconsistent options and std::runtime_error, naming the seed, when max_attempts attempts
/// all fail.
GeneratedScene generate_feasible_scene(std::uint64_t seed, const GeneratorOptions& options = {});

}  // namespace rrsim
