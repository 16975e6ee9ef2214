// Imports one mesh file as `rrsim` would and says what came of it: one line per object
// (name, vertices, triangles), the warnings, and exit 0; or the one-line error and exit 2.
// With --model, each object is also modeled by primitives (model_mesh), as `rrsim model` does.
// Driven over many files by tests/cli/mesh_testmodels.py to show that no file crashes it.

#include "rrsim/geometry/mesh_model.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/mesh_import.hpp"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  const bool model = argc == 3 && std::string(argv[1]) == "--model";
  if (argc != 2 && !model) {
    std::cerr << "usage: rrsim_mesh_probe [--model] FILE\n";
    return 2;
  }
  const char* file = argv[argc - 1];
  rrsim::ImportedMesh mesh;
  try {
    mesh = rrsim::import_mesh(file);
  } catch (const rrsim::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Anything but an InputError is a bug of rrsim: the driver fails on exit 3.
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
  try {
    std::size_t triangles = 0;
    for (const rrsim::MeshObject& o : mesh.objects) {
      std::cout << "object '" << o.name << "': " << o.mesh.vertices.size() << " vertices, " << o.mesh.triangles.size()
                << " triangles";
      if (model) {
        const rrsim::MeshModel m = rrsim::model_mesh(o.mesh);
        std::cout << ", model of " << m.primitives.size() << " primitives, coverage " << m.coverage;
      }
      std::cout << "\n";
      triangles += o.mesh.triangles.size();
    }
    for (const std::string& w : mesh.warnings) std::cout << "warning: " << w << "\n";
    std::cout << "imported " << mesh.objects.size() << " objects, " << triangles << " triangles\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "internal error: model_mesh: " << e.what() << "\n";
    return 3;
  }
}
