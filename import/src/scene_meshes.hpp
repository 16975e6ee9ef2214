#pragma once
/// @file
/// The mesh obstacles of a scene, imported and modeled (mesh_file_model.hpp): their primitives
/// join the scene's obstacles, named "<mesh>.<object>_<k>", and the mesh itself stays for the
/// exact final check of solutions and paths. Private to the import layer.

#include "rrsim/kinematics/scene.hpp"

namespace rrsim::detail {

/// Models every mesh of `scene`, appending the primitives to scene.obstacles. Throws InputError
/// naming the mesh file when it cannot be read, or the scene when a primitive's name is taken.
void model_scene_meshes(Scene& scene);

}  // namespace rrsim::detail
