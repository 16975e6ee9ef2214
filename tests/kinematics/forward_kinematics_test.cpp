#include "rrsim/kinematics/forward_kinematics.hpp"

#include "rrsim/kinematics/jacobian.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <stdexcept>

// forward_kinematics and the Jacobians make no allocation per call (Eigen's dynamic types use
// malloc and escape the count, but the kinematics code uses none of them).
#include "allocation_counter.hpp"
#include "random_chains.hpp"

using rrsim::test::allocation_count;
using rrsim::test::random_chain;
using rrsim::test::random_q;

namespace rrsim {
namespace {

constexpr double kDeg = M_PI / 180.0;

Chain paper14() {
  return make_chain(parse_composition("R P P' P P' P P' P P' P P' R P R"),
                    {0.2, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.05, 0.05, 0.12}, 0.02,
                    {{-170 * kDeg, 170 * kDeg}});
}

// The spec formula written out with 4x4 homogeneous matrices, independently of the workspace code:
// T = Base Tz(l0) prod_i( Rot(axis_i, q_i) Tz(l_i) ).
struct ReferenceFk {
  std::vector<Eigen::Matrix4d> link_frames;  // frame of Li at its start point, i = 0..n
  Eigen::Matrix4d tool;

  ReferenceFk(const Chain& chain, const Eigen::VectorXd& q) {
    auto tz = [](double l) {
      Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
      T(2, 3) = l;
      return T;
    };
    auto rot = [](JointAxis axis, double a) {
      Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
      const double c = std::cos(a), s = std::sin(a);
      if (axis == JointAxis::x) {
        T.block<3, 3>(0, 0) << 1, 0, 0, 0, c, -s, 0, s, c;
      } else if (axis == JointAxis::y) {
        T.block<3, 3>(0, 0) << c, 0, s, 0, 1, 0, -s, 0, c;
      } else {
        T.block<3, 3>(0, 0) << c, -s, 0, s, c, 0, 0, 0, 1;
      }
      return T;
    };
    Eigen::Matrix4d T = chain.base.matrix();
    link_frames.push_back(T);
    T = T * tz(chain.lengths[0]);
    for (int i = 0; i < chain.dof(); ++i) {
      T = T * rot(chain.axes[i], q[i]);
      link_frames.push_back(T);
      T = T * tz(chain.lengths[i + 1]);
    }
    tool = T;
  }
};

TEST(KinematicsWorkspace, IsSizedForTheChain) {
  const Chain chain = paper14();
  const KinematicsWorkspace ws(chain);
  EXPECT_EQ(ws.points.size(), 16u);
  EXPECT_EQ(ws.rotations.size(), 15u);
  EXPECT_EQ(ws.joint_axes.size(), 14u);
}

TEST(ForwardKinematics, AgreesWithTheSpecFormulaOnRandomChains) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> dof(3, 64);
  for (int trial = 0; trial < 300; ++trial) {
    const Chain chain = random_chain(rng, trial < 2 ? (trial == 0 ? 3 : 64) : dof(rng));
    const int n = chain.dof();
    KinematicsWorkspace ws(chain);
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd q = random_q(rng, n);
      forward_kinematics(chain, ws, q);
      const ReferenceFk ref(chain, q);
      const double tol = 1e-13 * (1.0 + chain.reach());
      for (int i = 0; i <= n; ++i) {
        const Eigen::Matrix4d& F = ref.link_frames[i];
        EXPECT_LT((ws.points[i] - F.block<3, 1>(0, 3)).norm(), tol) << "trial " << trial << " point " << i;
        EXPECT_LT((ws.rotations[i] - F.block<3, 3>(0, 0)).cwiseAbs().maxCoeff(), 1e-13)
            << "trial " << trial << " rotation " << i;
        if (i >= 1) {
          // Joint Ji's world axis is its local axis in Li's frame (which the joint does not move).
          const Eigen::Vector3d w = F.block<3, 3>(0, 0) * axis_vector(chain.axes[i - 1]);
          EXPECT_LT((ws.joint_axes[i - 1] - w).norm(), 1e-13) << "trial " << trial << " axis " << i;
        }
      }
      EXPECT_LT((ws.points[n + 1] - ref.tool.block<3, 1>(0, 3)).norm(), tol) << "trial " << trial;
      EXPECT_LT((ws.tool.matrix() - ref.tool).cwiseAbs().maxCoeff(), tol) << "trial " << trial;
      EXPECT_EQ(ws.tool.translation(), ws.points[n + 1]);
    }
  }
}

// forward_kinematics_to(last): the frames of L0..L`last` exactly as the whole FK gives them, the
// rest of the workspace untouched; a link beyond the chain is refused.
TEST(ForwardKinematics, UpToALinkComputesThoseFramesAlone) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const Chain chain = random_chain(rng, 3 + trial);
    const int n = chain.dof();
    const Eigen::VectorXd q = random_q(rng, n);
    KinematicsWorkspace whole(chain);
    forward_kinematics(chain, whole, q);
    const int last = trial % (n + 1);
    KinematicsWorkspace part(chain);
    const Eigen::Vector3d stale(7.0, 8.0, 9.0);
    for (Eigen::Vector3d& p : part.points) p = stale;
    forward_kinematics_to(chain, part, q, last);
    for (int i = 0; i <= n + 1; ++i) {
      if (i <= last + 1) {
        EXPECT_EQ(part.points[i], whole.points[i]) << "trial " << trial << " point " << i;
      } else {
        EXPECT_EQ(part.points[i], stale) << "trial " << trial << " point " << i << " beyond L" << last;
      }
    }
    for (int i = 0; i <= last; ++i) EXPECT_EQ(part.rotations[i], whole.rotations[i]) << "trial " << trial;
    for (int i = 0; i < last; ++i) EXPECT_EQ(part.joint_axes[i], whole.joint_axes[i]) << "trial " << trial;
    EXPECT_THROW(forward_kinematics_to(chain, part, q, n + 1), std::invalid_argument);
    EXPECT_THROW(forward_kinematics_to(chain, part, q, -1), std::invalid_argument);
  }
}

TEST(ForwardKinematics, LinksAreStraightAndOfTheirLengths) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Chain chain = random_chain(rng, 3 + trial);
    KinematicsWorkspace ws(chain);
    forward_kinematics(chain, ws, random_q(rng, chain.dof()));
    for (int i = 0; i <= chain.dof(); ++i) {
      const Eigen::Vector3d d = ws.points[i + 1] - ws.points[i];
      EXPECT_NEAR(d.norm(), chain.lengths[i], 1e-14);
      EXPECT_LT((d - chain.lengths[i] * ws.rotations[i].col(2)).norm(), 1e-14);
      EXPECT_LT((ws.rotations[i].transpose() * ws.rotations[i] - Eigen::Matrix3d::Identity()).norm(), 1e-13);
    }
  }
}

// References printed by the checker itself (/work/shared/tools/rrcheck.py, class Robot, fk()):
//   import math, rrcheck
//   r = rrcheck.Robot({'joints': "R P P' P P' P P' P P' P P' R P R",
//                      'links': [0.2] + [0.15]*11 + [0.05, 0.05, 0.12], 'radius': 0.02,
//                      'limits': [-170, 170], 'base': {'position': [0,0,0], 'rpy': [0,0,0]}})
//   pts, R = r.fk([math.radians(v) for v in [0,0,90,25,0,-25,0,18,0,-18,30,0,-40,15]])
//   print(repr(pts[-1]), repr(pts[7]), [repr(x) for row in R for x in row])
// The tip is also the goal of /work/shared/scenes/paper14.yaml to its 9 printed digits.
TEST(ForwardKinematics, MatchesRrcheckOnPaper14) {
  const Chain chain = paper14();
  KinematicsWorkspace ws(chain);
  Eigen::VectorXd q(14);
  q << 0, 0, 90, 25, 0, -25, 0, 18, 0, -18, 30, 0, -40, 15;
  forward_kinematics(chain, ws, q * kDeg);
  const Eigen::Vector3d tip(1.443194742945148, -0.11021668318798238, 0.3348862223348869);
  const Eigen::Vector3d j7(0.5718923361109949, -0.12678547852220984, 0.5);
  Eigen::Matrix3d R;
  R << -0.6270398143091548, -0.4082927927921843, 0.6634139481689384, 0.19826689127414612, 0.7399421116938479,
      0.6427876096865391, -0.753333466066407, 0.5345864445494362, -0.3830222215594889;
  EXPECT_LT((ws.points[15] - tip).norm(), 1e-15);
  EXPECT_LT((ws.points[7] - j7).norm(), 1e-15);
  EXPECT_LT((ws.tool.linear() - R).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((ws.points[15] - Eigen::Vector3d(1.443194743, -0.110216683, 0.334886222)).norm(), 1e-9);

  forward_kinematics(chain, ws, Eigen::VectorXd::Zero(14));
  EXPECT_EQ(ws.points[15], Eigen::Vector3d(0, 0, 2.07));
  EXPECT_EQ(ws.points[7], Eigen::Vector3d(0, 0, 1.1));
}

// As above, for r = rrcheck.Robot({'joints': "RP'P RPR", 'links': [0.1, 0.3, 0.25, 0.0, 0.2, 0.07, 0.05],
//   'radius': 0.03, 'limits': [-120, 120], 'base': {'position': [0.5, -0.2, 0.1], 'rpy': [10, -20, 30]}})
// at q = radians([15, -30, 45, 60, -75, 90]): every point, and the tool rotation.
TEST(ForwardKinematics, MatchesRrcheckWithABasePoseAndAZeroLength) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = rpy_to_rotation(Eigen::Vector3d(10, -20, 30) * kDeg);
  base.translation() = Eigen::Vector3d(0.5, -0.2, 0.1);
  const Chain chain = make_chain(parse_composition("RP'P RPR"), {0.1, 0.3, 0.25, 0.0, 0.2, 0.07, 0.05}, 0.03,
                                 {{-120 * kDeg, 120 * kDeg}}, base);
  KinematicsWorkspace ws(chain);
  Eigen::VectorXd q(6);
  q << 15, -30, 45, 60, -75, 90;
  forward_kinematics(chain, ws, q * kDeg);
  const std::vector<Eigen::Vector3d> expected{
      {0.5, -0.2, 0.1},
      {0.4795125871297138, -0.2318795777597168, 0.19254165783983235},
      {0.41805034851885514, -0.32751831103886714, 0.47016663135932935},
      {0.29302973237739516, -0.47990081167877785, 0.6239503074707338},
      {0.29302973237739516, -0.47990081167877785, 0.6239503074707338},
      {0.326384126317252, -0.6613513181696519, 0.7011720537544726},
      {0.27313188226448043, -0.7007436129315694, 0.6785347920664004},
      {0.2350945650839293, -0.7288809663329391, 0.6623653194320632}};
  Eigen::Matrix3d R;
  R << -0.37649641620524393, 0.5286922065503405, -0.7607463436110224, 0.7884693140458131, -0.24825768514730262,
      -0.5627470680273934, -0.486381115374284, -0.8116974020521655, -0.32338945268674524;
  ASSERT_EQ(ws.points.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_LT((ws.points[i] - expected[i]).norm(), 1e-15) << i;
  EXPECT_LT((ws.tool.linear() - R).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(ForwardKinematics, ToolPoseIsTheWorkspaceToolFrame) {
  std::mt19937 rng(3);
  const Chain chain = random_chain(rng, 9);
  const Eigen::VectorXd q = random_q(rng, 9);
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, q);
  EXPECT_TRUE(tool_pose(chain, q).isApprox(ws.tool, 0.0));
}

TEST(ForwardKinematics, RefusesAConfigurationOrWorkspaceOfTheWrongSize) {
  const Chain chain = paper14();
  KinematicsWorkspace ws(chain);
  EXPECT_THROW(forward_kinematics(chain, ws, Eigen::VectorXd::Zero(13)), std::invalid_argument);
  std::mt19937 rng(5);
  const Chain other = random_chain(rng, 5);
  KinematicsWorkspace small(other);
  EXPECT_THROW(forward_kinematics(chain, small, Eigen::VectorXd::Zero(14)), std::invalid_argument);
}

TEST(ForwardKinematics, AllocatesNothing) {
  std::mt19937 rng(9);
  const Chain chain = random_chain(rng, 64);
  KinematicsWorkspace ws(chain);
  const Eigen::VectorXd q = random_q(rng, 64);
  Eigen::MatrixXd J(6, 64);
  const long before = allocation_count.load();
  for (int k = 0; k < 10; ++k) {
    forward_kinematics(chain, ws, q);
    tool_jacobian(chain, ws, J);
    link_point_jacobian(chain, ws, 30, 0.1, J);
  }
  EXPECT_EQ(allocation_count.load() - before, 0);
}

}  // namespace
}  // namespace rrsim
