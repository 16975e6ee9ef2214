#include "kdl_peer.hpp"

#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <chrono>
#include <stdexcept>
#include <string>

namespace rrsim::bench {
namespace {

KDL::Frame to_kdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  const Eigen::Vector3d p = X.translation();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

Eigen::Isometry3d from_kdl(const KDL::Frame& F) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()[r] = F.p(r);
  }
  return X;
}

KDL::Joint::JointType joint_type(JointAxis axis) {
  switch (axis) {
    case JointAxis::x:
      return KDL::Joint::RotX;
    case JointAxis::y:
      return KDL::Joint::RotY;
    case JointAxis::z:
      break;
  }
  return KDL::Joint::RotZ;
}

KDL::Chain to_kdl(const Chain& chain) {
  KDL::Chain out;
  out.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::Fixed), to_kdl(chain.base)));
  out.addSegment(KDL::Segment("L0", KDL::Joint(KDL::Joint::Fixed), KDL::Frame(KDL::Vector(0.0, 0.0, chain.lengths[0]))));
  for (int i = 0; i < chain.dof(); ++i) {
    const std::string number = std::to_string(i + 1);
    out.addSegment(KDL::Segment(std::string("L").append(number), KDL::Joint(std::string("J").append(number), joint_type(chain.axes[i])),
                                KDL::Frame(KDL::Vector(0.0, 0.0, chain.lengths[i + 1]))));
  }
  return out;
}

KDL::JntArray limit_array(const Chain& chain, bool upper) {
  KDL::JntArray limits(static_cast<unsigned int>(chain.dof()));
  for (int i = 0; i < chain.dof(); ++i) limits(i) = upper ? chain.limits[i].upper : chain.limits[i].lower;
  return limits;
}

}  // namespace

struct KdlPeer::Solvers {
  Solvers(const Chain& rrsim_chain, const PeerSettings& peer_settings)
      : chain(rrsim_chain),
        settings(peer_settings),
        kdl_chain(to_kdl(rrsim_chain)),
        q_min(limit_array(rrsim_chain, false)),
        q_max(limit_array(rrsim_chain, true)),
        lma(kdl_chain, Eigen::Matrix<double, 6, 1>::Ones(), peer_settings.lma_eps, peer_settings.max_iterations),
        fk(kdl_chain),
        velocity(kdl_chain),
        nr_jl(kdl_chain, q_min, q_max, fk, velocity, static_cast<unsigned int>(peer_settings.max_iterations),
              peer_settings.nr_jl_eps),
        q_init(static_cast<unsigned int>(rrsim_chain.dof())),
        q_out(static_cast<unsigned int>(rrsim_chain.dof())),
        ws(rrsim_chain) {}

  template <typename Solver>
  PeerResult solve(Solver& solver, bool keep_limits, const Eigen::Isometry3d& goal, const Eigen::VectorXd& q0) {
    if (q0.size() != chain.dof()) {
      throw std::invalid_argument("KdlPeer: q0 has " + std::to_string(q0.size()) + " values, the chain has " +
                                  std::to_string(chain.dof()) + " joints");
    }
    q_init.data = q0;
    const KDL::Frame target = to_kdl(goal);
    const auto start = std::chrono::steady_clock::now();
    const int status = solver.CartToJnt(q_init, target, q_out);
    const auto stop = std::chrono::steady_clock::now();

    PeerResult result;
    result.q = q_out.data;
    result.microseconds = std::chrono::duration<double, std::micro>(stop - start).count();
    result.kdl_status = status;
    result.within_limits = true;
    for (int i = 0; i < chain.dof(); ++i) {
      result.within_limits = result.within_limits && result.q[i] >= chain.limits[i].lower && result.q[i] <= chain.limits[i].upper;
    }
    rrsim::forward_kinematics(chain, ws, result.q);
    result.position_error = (ws.tool.translation() - goal.translation()).norm();
    result.orientation_error = rotation_angle_between(goal.linear(), ws.tool.linear());
    result.success = result.q.allFinite() && result.position_error <= settings.position_tolerance &&
                     result.orientation_error <= settings.orientation_tolerance &&
                     (!keep_limits || result.within_limits);
    return result;
  }

  Chain chain;
  PeerSettings settings;
  KDL::Chain kdl_chain;
  KDL::JntArray q_min;
  KDL::JntArray q_max;
  KDL::ChainIkSolverPos_LMA lma;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainIkSolverVel_pinv velocity;
  KDL::ChainIkSolverPos_NR_JL nr_jl;
  KDL::JntArray q_init;
  KDL::JntArray q_out;
  KinematicsWorkspace ws;
};

KdlPeer::KdlPeer(const Chain& chain, const PeerSettings& settings)
    : solvers_(std::make_unique<Solvers>(chain, settings)) {}

KdlPeer::~KdlPeer() = default;
KdlPeer::KdlPeer(KdlPeer&&) noexcept = default;
KdlPeer& KdlPeer::operator=(KdlPeer&&) noexcept = default;

PeerResult KdlPeer::solve_lma(const Eigen::Isometry3d& goal, const Eigen::VectorXd& q0) {
  return solvers_->solve(solvers_->lma, false, goal, q0);
}

PeerResult KdlPeer::solve_nr_jl(const Eigen::Isometry3d& goal, const Eigen::VectorXd& q0) {
  return solvers_->solve(solvers_->nr_jl, true, goal, q0);
}

Eigen::Isometry3d KdlPeer::forward_kinematics(const Eigen::VectorXd& q) {
  if (q.size() != solvers_->chain.dof()) {
    throw std::invalid_argument("KdlPeer: q has " + std::to_string(q.size()) + " values, the chain has " +
                                std::to_string(solvers_->chain.dof()) + " joints");
  }
  KDL::JntArray joints(static_cast<unsigned int>(q.size()));
  joints.data = q;
  KDL::Frame tool;
  if (solvers_->fk.JntToCart(joints, tool) < 0) throw std::runtime_error("KdlPeer: KDL forward kinematics failed");
  return from_kdl(tool);
}

}  // namespace rrsim::bench
