#include "rrsim/import/mesh_file_model.hpp"

#include "rrsim/import/input_error.hpp"

#include <cctype>
#include <chrono>
#include <set>
#include <stdexcept>

namespace rrsim {
namespace {

// A readable obstacle name stem: letters, digits and underscores of the object's name.
std::string stem_of(const std::string& name, std::size_t index) {
  std::string stem;
  for (const char c : name) stem += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (stem.empty()) stem = "object" + std::to_string(index + 1);
  return stem;
}

// Appends `part` to `whole`, shifting its vertex indices.
void append_mesh(TriangleMesh& whole, const TriangleMesh& part) {
  const int offset = static_cast<int>(whole.vertices.size());
  whole.vertices.insert(whole.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (const auto& t : part.triangles) whole.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

}  // namespace

MeshFileModel model_mesh_file(const std::filesystem::path& file, const MeshImportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ImportedMesh imported = import_mesh(file, options);
  MeshFileModel out;
  out.warnings = std::move(imported.warnings);
  std::set<std::string> used;
  for (std::size_t i = 0; i < imported.objects.size(); ++i) {
    const MeshObject& object = imported.objects[i];
    ObjectModel result;
    result.name = object.name.empty() ? "object" + std::to_string(i + 1) : object.name;
    result.triangles = object.mesh.triangles.size();
    try {
      result.model = model_mesh(object.mesh);
    } catch (const std::invalid_argument& error) {
      throw InputError(file, 0, "objects[" + std::to_string(i) + "]", error.what());
    }
    std::string stem = stem_of(object.name, i);
    while (used.count(stem + "_1") > 0) stem += "_";
    for (std::size_t k = 0; k < result.model.primitives.size(); ++k) {
      const std::string name = stem + "_" + std::to_string(k + 1);
      used.insert(name);
      result.primitive_names.push_back(name);
    }
    append_mesh(out.mesh, object.mesh);
    out.objects.push_back(std::move(result));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rrsim
