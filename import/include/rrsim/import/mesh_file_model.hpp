#pragma once
/// @file
/// A mesh file imported (mesh_import.hpp) and each of its objects modeled by primitives
/// (geometry/mesh_model.hpp), with the primitives named: the one path from a file to a model,
/// for `rrsim model` and for the mesh obstacles of a scene.

#include "rrsim/geometry/mesh_model.hpp"
#include "rrsim/import/mesh_import.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace rrsim {

/// One object of the file, its model and its primitives' names.
struct ObjectModel {
  std::string name;
  std::size_t triangles = 0;
  MeshModel model;
  std::vector<std::string> primitive_names;  ///< one per model.primitives
};

/// Every object of a file, modeled.
struct MeshFileModel {
  std::vector<ObjectModel> objects;
  std::vector<std::string> warnings;  ///< of the import
  TriangleMesh mesh;                  ///< all objects together, in W
  double seconds = 0.0;               ///< import and modeling
};

/// Imports `file` and models each object. Primitives are named "<object>_<k>" (k from 1), the
/// object's name kept to letters, digits and underscores, unique within the file. Throws
/// InputError naming the file when it cannot be read or an object cannot be modeled.
MeshFileModel model_mesh_file(const std::filesystem::path& file, const MeshImportOptions& options = {});

}  // namespace rrsim
