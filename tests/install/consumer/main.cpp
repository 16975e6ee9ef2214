// A user's program built against an installed rrsim: load a scene, run forward kinematics.
#include <rrsim/import/scene_loader.hpp>
#include <rrsim/kinematics/forward_kinematics.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const rrsim::Scene scene = rrsim::load_scene(argv[1]);
  rrsim::KinematicsWorkspace ws(scene.robot);
  rrsim::forward_kinematics(scene.robot, ws, Eigen::VectorXd::Zero(scene.robot.dof()));
  std::cout << scene.name << ": " << scene.robot.dof() << " joints, tool at z "
            << ws.tool.translation().z() << "\n";
  return 0;
}
