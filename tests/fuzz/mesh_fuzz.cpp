// Fuzz target: mesh file bytes -> import_mesh (assimp, limits, repair) -> model_mesh of every
// object. The bytes go to a temporary file whose extension is guessed from the content, as a
// user's file would be named. Contract: import may throw rrsim::InputError, modeling
// std::invalid_argument (a mesh without triangles, as documented); nothing else may escape, and
// nothing may crash, leak, hang or trigger undefined behaviour.

#include "fuzz_target.hpp"

#include "rrsim/geometry/mesh_model.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/mesh_import.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <fstream>
#include <string>
#include <string_view>

namespace {

std::string_view extension_for(std::string_view bytes) {
  auto starts = [&](std::string_view prefix) { return bytes.substr(0, prefix.size()) == prefix; };
  if (starts("ply")) return ".ply";
  if (starts("OFF") || starts("COFF") || starts("NOFF")) return ".off";
  if (starts("glTF")) return ".glb";
  if (starts("{")) return ".gltf";
  if (starts("<")) return ".dae";
  if (starts("v ") || starts("#") || starts("o ") || starts("f ")) return ".obj";
  return ".stl";  // ASCII "solid ..." or binary
}

/// A file of this process that is removed again.
struct TemporaryFile {
  std::filesystem::path path;
  ~TemporaryFile() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  TemporaryFile file{std::filesystem::temp_directory_path() /
                     ("rrsim_fuzz_mesh_" + std::to_string(::getpid()) + std::string(extension_for(bytes)))};
  {
    std::ofstream out(file.path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  rrsim::MeshImportOptions options;
  options.max_triangles = 200'000;  // the cap itself is under test; keeps each input small
  rrsim::ImportedMesh imported;
  try {
    imported = rrsim::import_mesh(file.path, options);
  } catch (const rrsim::InputError&) {
    return 0;
  }
  for (const rrsim::MeshObject& object : imported.objects) {
    try {
      (void)rrsim::model_mesh(object.mesh);
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
