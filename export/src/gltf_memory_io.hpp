#pragma once
/// @file
/// assimp's exporter writing into memory: the files it would create (a .gltf and its .bin
/// buffer, or one .glb) are captured by name, so that they can be written atomically and the
/// .gltf still names its buffer by the real file name.

#include "rrsim/export/gltf_export.hpp"

#include <filesystem>
#include <string>
#include <vector>

struct aiScene;

namespace rrsim::gltf_detail {

/// Runs assimp's exporter `format` ("gltf2", "glb2") on `scene` as if writing `file`. Throws
/// std::runtime_error with assimp's reason when it fails or writes outside the file's folder.
std::vector<ExportedFile> export_to_memory(const aiScene& scene, const std::string& format,
                                           const std::filesystem::path& file);

}  // namespace rrsim::gltf_detail
