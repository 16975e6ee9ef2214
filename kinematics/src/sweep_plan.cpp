#include "rrsim/kinematics/sweep_plan.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

namespace rrsim {
namespace {

/// How well joint j moves point p perpendicular to the unit direction `keep` (zero: all directions).
double point_leverage(const KinematicsWorkspace& ws, int j, const Vec3& p, const Vec3& keep) {
  Vec3 v = ws.joint_axes[j].cross(p - ws.points[j + 1]);
  if (keep.squaredNorm() > 0) v -= keep * keep.dot(v);
  return v.norm();
}

/// Nearest free joint below `below` (0-based) scoring at least `threshold`, or -1.
template <class Score>
int nearest_free(const std::vector<bool>& used, int below, double threshold, const Score& score) {
  for (int j = below - 1; j >= 0; --j) {
    if (!used[j] && score(j) >= threshold) return j;
  }
  return -1;
}

/// The wrist centre: the point nearest to the last three joint axes, if they meet.
bool wrist_centre(const KinematicsWorkspace& ws, int first, Vec3& centre) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Vec3 b = Vec3::Zero();
  for (int j = first; j < first + 3; ++j) {
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - ws.joint_axes[j] * ws.joint_axes[j].transpose();
    A += P;
    b += P * ws.points[j + 1];
  }
  if (std::abs(A.determinant()) < 1e-9) return false;
  centre = A.ldlt().solve(b);
  for (int j = first; j < first + 3; ++j) {
    const Vec3 r = centre - ws.points[j + 1];
    if ((r - ws.joint_axes[j] * ws.joint_axes[j].dot(r)).norm() > 1e-9) return false;
  }
  return true;
}

}  // namespace

const char* to_string(BlockKind kind) {
  switch (kind) {
    case BlockKind::thick_hole: return "thick_hole";
    case BlockKind::thin_hole: return "thin_hole";
    case BlockKind::thick_gap: return "thick_gap";
    case BlockKind::thin_gap: return "thin_gap";
    case BlockKind::contact: return "contact";
    case BlockKind::position: return "position";
    case BlockKind::orientation: return "orientation";
  }
  return "unknown";
}

SweepPlan plan_sweep(const Chain& chain, const ConstraintEquations& equations, const KinematicsWorkspace& ws,
                     int position_choice) {
  SweepPlan plan;
  const int n = chain.dof();
  std::vector<bool> used(n, false);
  int position_limit = n;  // position joints come from below this
  plan.positioned_point = n + 1;
  if (equations.orientation && n >= 6) {
    const int first = n - 3;
    for (int j = first; j < n; ++j) used[j] = true;
    Vec3 centre;
    if (wrist_centre(ws, first, centre)) {
      plan.wrist_centre = true;
      // The wrist centre is the joint position it coincides with (R P R: the middle joint).
      int nearest = first + 1;
      for (int p = first + 1; p <= n; ++p) {
        if ((ws.points[p] - centre).norm() < (ws.points[nearest] - centre).norm()) nearest = p;
      }
      plan.positioned_point = (ws.points[nearest] - centre).norm() < 1e-9 ? nearest : n + 1;
      plan.wrist_centre = plan.positioned_point != n + 1;
    }
    position_limit = first;
  }
  const Vec3& p_positioned = plan.positioned_point == n + 1 ? ws.tool.translation() : ws.points[plan.positioned_point];
  plan.offset_T = ws.tool.linear().transpose() * (ws.tool.translation() - p_positioned);

  std::vector<int> order(equations.passages.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return equations.passages[a].link < equations.passages[b].link; });
  std::vector<SynthesisBlock> passage_blocks;
  for (int index : order) {
    const PassageEquations& p = equations.passages[index];
    const int M = p.link;
    const Vec3 d = ws.rotations[std::min(M, n)].col(2);
    const Vec3& pM = ws.points[M];
    // J_M turns the link when its axis is across the link; an R joint there cannot.
    const int m = nearest_free(used, M, 0.5, [&](int j) { return ws.joint_axes[j].cross(d).norm(); });
    SynthesisBlock block;
    block.passage = index;
    if (m < 0) {
      plan.failure = "no free joint turns L" + std::to_string(M) + " for its passage";
      continue;
    }
    used[m] = true;
    auto take = [&](int below, auto score) {
      const int j = nearest_free(used, below, 0.02, score);
      if (j >= 0) used[j] = true;
      return j;
    };
    switch (p.model) {
      case PassageModel::thick_hole: {
        const int k = take(m, [&](int j) { return ws.joint_axes[j].cross(ws.joint_axes[m]).norm() * 0.1; });
        const int jj = k < 0 ? -1 : take(k, [&](int j) { return point_leverage(ws, j, pM, p.wall->normal); });
        const int ii = jj < 0 ? -1 : take(jj, [&](int j) { return point_leverage(ws, j, pM, p.wall->normal); });
        block.kind = BlockKind::thick_hole;
        block.joints = {ii, jj, k, m};
        block.joint_count = 4;
        break;
      }
      case PassageModel::thin_hole:
        block.kind = BlockKind::thin_hole;
        block.joints = {take(m, [&](int j) { return point_leverage(ws, j, pM, Vec3::Zero()); }), m, 0, 0};
        block.joint_count = 2;
        break;
      case PassageModel::thick_gap:
        block.kind = BlockKind::thick_gap;
        block.joints = {take(m, [&](int j) { return std::abs(ws.joint_axes[j].cross(pM - ws.points[j + 1]).dot(p.wall->u)); }), m, 0, 0};
        block.joint_count = 2;
        break;
      case PassageModel::thin_gap:
        // One joint suffices: the one at the link's start already turns the crossing across the slot.
        block.kind = BlockKind::thin_gap;
        block.joints = {m, 0, 0, 0};
        block.joint_count = 1;
        break;
    }
    if (std::any_of(block.joints.begin(), block.joints.begin() + block.joint_count, [](int j) { return j < 0; })) {
      plan.failure = "too few free joints before L" + std::to_string(M) + " for its " + to_string(block.kind);
      continue;
    }
    passage_blocks.push_back(block);
  }

  for (std::size_t c = 0; c < equations.contacts.size(); ++c) {
    const ContactEquations& contact = equations.contacts[c];
    // Balls and pillars have the paper's closed form; walls and links are left to the Newton finish.
    if (!contact.obstacle || std::holds_alternative<Wall>(*contact.obstacle)) continue;
    const Vec3 middle = 0.5 * (ws.points[contact.link] + ws.points[contact.link + 1]);
    const int k = nearest_free(used, contact.link, 0.02, [&](int j) { return point_leverage(ws, j, middle, Vec3::Zero()); });
    if (k < 0) continue;  // the Newton finish still sees the contact's equation
    used[k] = true;
    SynthesisBlock block;
    block.kind = BlockKind::contact;
    block.joints = {k, 0, 0, 0};
    block.joint_count = 1;
    block.contact = static_cast<int>(c);
    passage_blocks.push_back(block);
  }

  plan.blocks = passage_blocks;
  // Position: three free joints, the most distal first, each kept only when it adds a direction the
  // others lack. Distal joints move fewer of the links already threaded, so the sweeps stay nearly
  // triangular (a block disturbs only the blocks before it in the chain) and converge fast. When no
  // such triple exists, the greedy best-conditioned one (largest lever, then area, then volume).
  if (equations.position) {
    auto column_of = [&](int j) { return Vec3(ws.joint_axes[j].cross(p_positioned - ws.points[j + 1])); };
    auto independence = [](const std::array<Vec3, 3>& column, int found, const Vec3& c) {
      const double lever = c.norm();
      if (lever < 0.02) return 0.0;
      if (found == 0) return 1.0;
      if (found == 1) return column[0].cross(c).norm() / (column[0].norm() * lever);
      const Vec3 normal = column[0].cross(column[1]);
      return std::abs(normal.dot(c)) / (normal.norm() * lever);
    };
    std::array<int, 3> chosen{-1, -1, -1};
    std::array<Vec3, 3> column;
    int found = 0;
    if (position_choice == 0) {
      for (int j = position_limit - 1; j >= 0 && found < 3; --j) {
        if (used[j] || independence(column, found, column_of(j)) < 0.15) continue;
        column[found] = column_of(j);
        chosen[found++] = j;
      }
    } else {
      // The position_choice-th best triple by normalised volume |c1 . (c2 x c3)| / (|c1| |c2| |c3|).
      std::vector<std::pair<double, std::array<int, 3>>> ranked;
      std::vector<int> free;
      for (int j = 0; j < position_limit; ++j) {
        if (!used[j] && column_of(j).norm() >= 0.02) free.push_back(j);
      }
      for (std::size_t a = 0; a < free.size(); ++a) {
        for (std::size_t b = a + 1; b < free.size(); ++b) {
          for (std::size_t c = b + 1; c < free.size(); ++c) {
            const Vec3 x = column_of(free[a]), y = column_of(free[b]), z = column_of(free[c]);
            ranked.push_back({std::abs(x.dot(y.cross(z))) / (x.norm() * y.norm() * z.norm()), {free[a], free[b], free[c]}});
          }
        }
      }
      std::sort(ranked.begin(), ranked.end(), [](const auto& l, const auto& r) { return l.first > r.first; });
      if (position_choice <= static_cast<int>(ranked.size()) && ranked[position_choice - 1].first > 0.05) {
        chosen = ranked[position_choice - 1].second;
        found = 3;
      } else {
        found = 3;  // no such alternative: say so rather than fall back to a plan already tried
        plan.failure = "no alternative position joints";
        return plan;
      }
    }
    for (int slot = 0; found < 3 && slot < 3; ++slot) {
      if (slot == 0) found = 0;
      double best = 1e-9;
      int pick = -1;
      for (int j = 0; j < position_limit; ++j) {
        if (used[j] || std::find(chosen.begin(), chosen.begin() + slot, j) != chosen.begin() + slot) continue;
        const Vec3 c = column_of(j);
        const double score = independence(column, slot, c) * c.norm();
        if (score > best) {
          best = score;
          pick = j;
        }
      }
      if (pick < 0) break;
      chosen[slot] = pick;
      column[slot] = column_of(pick);
      found = slot + 1;
    }
    if (found < 3) {
      plan.failure = "no three free joints can move the " + std::string(plan.wrist_centre ? "wrist centre" : "tool tip");
    } else {
      for (int j : chosen) used[j] = true;
      std::sort(chosen.begin(), chosen.end());
      plan.blocks.push_back({BlockKind::position, {chosen[0], chosen[1], chosen[2], 0}, 3, -1});
    }
  }
  if (equations.orientation && n >= 6) plan.blocks.push_back({BlockKind::orientation, {n - 3, n - 2, n - 1, 0}, 3, -1});
  std::vector<bool> in_block(n, false);
  for (const SynthesisBlock& block : plan.blocks) {
    for (int k = 0; k < block.joint_count; ++k) in_block[block.joints[k]] = true;
  }
  for (int j = 0; j < n; ++j) {
    if (!in_block[j]) plan.free_joints.push_back(j);
  }
  return plan;
}

Vec3 positioned_target(const SweepPlan& plan, const ConstraintEquations& equations) {
  return equations.goal_position - equations.goal_rotation * plan.offset_T;
}

std::string describe(const SweepPlan& plan, const ConstraintEquations& equations, const Scene& scene) {
  // Appended to one string (an ostringstream took 12k instructions of a 280k paper14 solve).
  std::string out;
  out.reserve(32 * plan.blocks.size());
  for (std::size_t b = 0; b < plan.blocks.size(); ++b) {
    const SynthesisBlock& block = plan.blocks[b];
    if (b) out += "; ";
    out += to_string(block.kind);
    if (block.passage >= 0) {
      const PassageEquations& p = equations.passages[block.passage];
      out += ' ';
      out += scene.obstacles[p.obstacle].name;
      out += " by L";
      out += std::to_string(p.link);
    }
    if (block.contact >= 0) {
      const ContactEquations& c = equations.contacts[block.contact];
      out += ' ';
      out += scene.obstacles[c.obstacle_index].name;
      out += " by L";
      out += std::to_string(c.link);
    }
    out += " (";
    for (int k = 0; k < block.joint_count; ++k) {
      out += k ? ", J" : "J";
      out += std::to_string(block.joints[k] + 1);
    }
    out += ')';
  }
  return out;
}

}  // namespace rrsim
