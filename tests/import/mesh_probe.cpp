// Imports one mesh file as `rrsim` would and says what came of it: one line per object
// (name, vertices, triangles), the warnings, and exit 0; or the one-line error and exit 2.
// Driven over many files by tests/cli/mesh_testmodels.py to show that no file crashes it.

#include "rrsim/import/input_error.hpp"
#include "rrsim/import/mesh_import.hpp"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: rrsim_mesh_probe FILE\n";
    return 2;
  }
  try {
    const rrsim::ImportedMesh mesh = rrsim::import_mesh(argv[1]);
    std::size_t triangles = 0;
    for (const rrsim::MeshObject& o : mesh.objects) {
      std::cout << "object '" << o.name << "': " << o.mesh.vertices.size() << " vertices, " << o.mesh.triangles.size()
                << " triangles\n";
      triangles += o.mesh.triangles.size();
    }
    for (const std::string& w : mesh.warnings) std::cout << "warning: " << w << "\n";
    std::cout << "imported " << mesh.objects.size() << " objects, " << triangles << " triangles\n";
    return 0;
  } catch (const rrsim::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Anything but an InputError is a bug of rrsim: the driver fails on exit 3.
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
}
