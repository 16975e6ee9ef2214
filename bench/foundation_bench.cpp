// Costs of the building blocks every solver step pays: forward kinematics, the tool
// Jacobian, link-to-wall distance and the whole validity test, on the paper14 sample.

#include "rrsim/geometry/clearance.hpp"
#include "rrsim/import/scene_loader.hpp"
#include "rrsim/kinematics/jacobian.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <benchmark/benchmark.h>

namespace {

const rrsim::Scene& paper14() {
  static const rrsim::Scene scene = rrsim::load_scene(RRSIM_SOURCE_DIR "/samples/paper14.yaml");
  return scene;
}

Eigen::VectorXd reference_configuration() {
  Eigen::VectorXd q(14);
  q << 0, 0, 90, 25, 0, -25, 0, 18, 0, -18, 30, 0, -40, 15;
  return q * M_PI / 180.0;
}

void forward_kinematics_paper14(benchmark::State& state) {
  const rrsim::Scene& scene = paper14();
  rrsim::KinematicsWorkspace ws(scene.robot);
  const Eigen::VectorXd q = reference_configuration();
  for (auto _ : state) {
    rrsim::forward_kinematics(scene.robot, ws, q);
    benchmark::DoNotOptimize(ws.tool);
  }
}
BENCHMARK(forward_kinematics_paper14);

void tool_jacobian_paper14(benchmark::State& state) {
  const rrsim::Scene& scene = paper14();
  rrsim::KinematicsWorkspace ws(scene.robot);
  rrsim::forward_kinematics(scene.robot, ws, reference_configuration());
  Eigen::MatrixXd J(6, scene.robot.dof());
  for (auto _ : state) {
    rrsim::tool_jacobian(scene.robot, ws, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(tool_jacobian_paper14);

void link_through_hole_distance(benchmark::State& state) {
  const rrsim::Scene& scene = paper14();
  rrsim::KinematicsWorkspace ws(scene.robot);
  rrsim::forward_kinematics(scene.robot, ws, reference_configuration());
  const rrsim::Segment link6{ws.points[6], ws.points[7]};
  for (auto _ : state) {
    benchmark::DoNotOptimize(rrsim::signed_distance(link6, scene.obstacles[0].shape));
  }
}
BENCHMARK(link_through_hole_distance);

void validity_test_paper14(benchmark::State& state) {
  const rrsim::Scene& scene = paper14();
  rrsim::KinematicsWorkspace ws(scene.robot);
  const Eigen::VectorXd q = reference_configuration();
  for (auto _ : state) {
    benchmark::DoNotOptimize(rrsim::check_configuration(scene, ws, q).valid);
  }
}
BENCHMARK(validity_test_paper14);

}  // namespace

BENCHMARK_MAIN();
