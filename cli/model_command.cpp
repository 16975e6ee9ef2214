#include "model_command.hpp"

#include "output_file.hpp"

#include "rrsim/export/render_model.hpp"
#include "rrsim/export/scene_writer.hpp"
#include "rrsim/geometry/mesh_model.hpp"
#include "rrsim/import/input_error.hpp"
#include "rrsim/import/mesh_file_model.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <variant>
#include <vector>

namespace rrsim::cli {
namespace {

std::string mm(double metres) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(std::abs(metres) < 0.01 ? 3 : 1) << metres * 1000.0;
  return text.str();
}

std::string mm(const Vec3& p) { return "(" + mm(p.x()) + ", " + mm(p.y()) + ", " + mm(p.z()) + ")"; }

std::string direction(const Vec3& d) {
  std::ostringstream text;
  text << std::setprecision(4) << "(" << (std::abs(d.x()) < 5e-5 ? 0.0 : d.x()) << ", "
       << (std::abs(d.y()) < 5e-5 ? 0.0 : d.y()) << ", " << (std::abs(d.z()) < 5e-5 ? 0.0 : d.z()) << ")";
  return text.str();
}

std::string describe(const Obstacle& shape) {
  std::ostringstream text;
  if (const auto* ball = std::get_if<Ball>(&shape)) {
    text << "ball radius " << mm(ball->radius) << " mm at " << mm(ball->center) << " mm";
  } else if (const auto* pillar = std::get_if<Pillar>(&shape)) {
    text << "pillar radius " << mm(pillar->radius) << " mm, axis " << mm(pillar->length.value_or(0.0))
         << " mm along " << direction(pillar->direction) << " through " << mm(pillar->point) << " mm";
  } else {
    const Wall& wall = std::get<Wall>(shape);
    text << "wall " << mm(wall.size.x()) << " x " << mm(wall.size.y()) << " mm, " << mm(wall.thickness)
         << " mm thick, centre " << mm(wall.center) << " mm, normal " << direction(wall.normal) << ", up "
         << direction(wall.v);
    for (const Opening& o : wall.openings) {
      // Thick for any link: steeper than 45 degrees impossible even for a link of no radius.
      const char* kind = is_thick(wall, o, 0.0) ? "thick" : "thin for a thin link";
      if (o.type == OpeningType::hole) {
        text << "; hole radius " << mm(o.half_width) << " mm at (u, v) = (" << mm(o.at.x()) << ", " << mm(o.at.y())
             << ") mm (" << kind << ")";
      } else {
        text << "; gap " << mm(2.0 * o.half_width) << " mm wide at u = " << mm(o.at.x()) << " mm (" << kind << ")";
      }
    }
  }
  return text.str();
}

nlohmann::json shape_json(const Obstacle& shape) {
  auto vec = [](const auto& v) {
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
    return a;
  };
  if (const auto* ball = std::get_if<Ball>(&shape)) {
    return {{"type", "ball"}, {"center", vec(ball->center)}, {"radius", ball->radius}};
  }
  if (const auto* pillar = std::get_if<Pillar>(&shape)) {
    return {{"type", "pillar"}, {"point", vec(pillar->point)}, {"direction", vec(pillar->direction)},
            {"radius", pillar->radius}, {"length", pillar->length.value_or(0.0)}};
  }
  const Wall& wall = std::get<Wall>(shape);
  nlohmann::json openings = nlohmann::json::array();
  for (const Opening& o : wall.openings) {
    if (o.type == OpeningType::hole) {
      openings.push_back({{"type", "hole"}, {"at", vec(o.at)}, {"radius", o.half_width}, {"thick", is_thick(wall, o, 0.0)}});
    } else {
      openings.push_back({{"type", "gap"}, {"at", o.at.x()}, {"width", 2.0 * o.half_width}, {"thick", is_thick(wall, o, 0.0)}});
    }
  }
  return {{"type", "wall"}, {"center", vec(wall.center)}, {"normal", vec(wall.normal)}, {"up", vec(wall.v)},
          {"thickness", wall.thickness}, {"size", vec(wall.size)}, {"openings", openings}};
}

void print_text(const ModelOptions& options, const std::vector<ObjectModel>& objects,
                const std::vector<std::string>& warnings, double seconds) {
  std::size_t triangles = 0;
  std::size_t primitives = 0;
  for (const ObjectModel& o : objects) {
    triangles += o.triangles;
    primitives += o.model.primitives.size();
  }
  std::cout << options.mesh << ": " << objects.size() << " object" << (objects.size() == 1 ? "" : "s") << ", "
            << triangles << " triangles, " << primitives << " primitives in " << std::fixed << std::setprecision(1)
            << seconds * 1000.0 << " ms\n";
  for (const std::string& w : warnings) std::cout << "  warning: " << w << "\n";
  for (const ObjectModel& o : objects) {
    std::cout << o.name << " (" << o.triangles << " triangles): " << o.model.primitives.size() << " primitive"
              << (o.model.primitives.size() == 1 ? "" : "s") << ", coverage " << std::setprecision(3)
              << 100.0 * o.model.coverage << "% (worst " << mm(o.model.worst_outside) << " mm outside), gap "
              << mm(o.model.hausdorff_gap) << " mm, " << std::setprecision(1) << o.model.seconds * 1000.0 << " ms\n";
    for (std::size_t k = 0; k < o.model.primitives.size(); ++k) {
      const ModeledPrimitive& p = o.model.primitives[k];
      std::cout << "  " << o.primitive_names[k] << " [" << p.role << "]: " << describe(p.shape) << "\n";
    }
    for (const std::string& w : o.model.warnings) std::cout << "  warning: " << w << "\n";
  }
  if (!options.out.empty()) std::cout << "wrote " << options.out << " (" << primitives << " obstacles)\n";
}

void print_json(const ModelOptions& options, const std::vector<ObjectModel>& objects,
                const std::vector<std::string>& warnings, double seconds) {
  nlohmann::json report = {{"mesh", options.mesh}, {"scale", options.scale}, {"seconds", seconds},
                           {"warnings", warnings}, {"objects", nlohmann::json::array()}};
  if (!options.out.empty()) report["out"] = options.out;
  for (const ObjectModel& o : objects) {
    nlohmann::json primitives = nlohmann::json::array();
    for (std::size_t k = 0; k < o.model.primitives.size(); ++k) {
      nlohmann::json p = shape_json(o.model.primitives[k].shape);
      p["name"] = o.primitive_names[k];
      p["role"] = o.model.primitives[k].role;
      primitives.push_back(p);
    }
    report["objects"].push_back({{"name", o.name},
                                 {"triangles", o.triangles},
                                 {"primitives", primitives},
                                 {"coverage", o.model.coverage},
                                 {"worst_outside", o.model.worst_outside},
                                 {"hausdorff_gap", o.model.hausdorff_gap},
                                 {"seconds", o.model.seconds},
                                 {"warnings", o.model.warnings}});
  }
  std::cout << report.dump(2) << "\n";
}

std::string percent(double fraction) {
  std::ostringstream text;
  text << std::setprecision(3) << 100.0 * fraction << "%";
  return text.str();
}

/// DIR/model.png: the primitives, named, with the mesh outlined over them, and the report.
void render_model(const ModelOptions& options, const std::vector<View>& views, const MeshFileModel& file,
                  std::vector<NamedObstacle> obstacles) {
  Scene scene;
  scene.name = std::filesystem::path(options.mesh).filename().string();
  scene.obstacles = std::move(obstacles);
  MeshObstacle mesh;
  mesh.name = scene.name;
  mesh.file = options.mesh;
  mesh.scale = options.scale;
  mesh.mesh = std::make_shared<const TriangleMesh>(file.mesh);
  scene.meshes.push_back(std::move(mesh));
  std::vector<std::string> report;
  for (const ObjectModel& o : file.objects) {
    std::string paragraph = o.name + " (" + std::to_string(o.triangles) + " triangles): coverage " +
                            percent(o.model.coverage) + ", gap " + mm(o.model.hausdorff_gap) + " mm;";
    for (std::size_t k = 0; k < o.model.primitives.size(); ++k) {
      paragraph += " " + o.primitive_names[k] + " " + o.model.primitives[k].role + (k + 1 < o.model.primitives.size() ? "," : ".");
    }
    report.push_back(paragraph);
  }
  const std::filesystem::path dir = prepare_output_folder(options.render, "--render");
  const std::string title = scene.name + ": " + std::to_string(file.objects.size()) + " object" +
                            (file.objects.size() == 1 ? "" : "s") + " modeled by " +
                            std::to_string(scene.obstacles.size()) + " primitives";
  write_png(dir / "model.png", render_model_sheet(scene, title, report, views).image);
}

}  // namespace

int run_model(const ModelOptions& options) {
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    throw InputError(options.mesh, 0, "--scale", "expected a positive finite number, got " + std::to_string(options.scale));
  }
  std::vector<View> views;
  try {
    views = parse_views(options.views);
  } catch (const std::invalid_argument& error) {
    throw InputError("", 0, "--view", error.what());
  }
  MeshImportOptions import_options;
  import_options.scale = options.scale;
  const MeshFileModel file = model_mesh_file(options.mesh, import_options);
  std::vector<NamedObstacle> obstacles;
  for (const ObjectModel& object : file.objects) {
    for (std::size_t k = 0; k < object.model.primitives.size(); ++k) {
      obstacles.push_back({object.primitive_names[k], object.model.primitives[k].shape});
    }
  }
  if (!options.out.empty()) write_output(options.out, obstacles_to_yaml(obstacles));
  if (!options.render.empty()) render_model(options, views, file, obstacles);
  if (options.json) {
    print_json(options, file.objects, file.warnings, file.seconds);
  } else {
    print_text(options, file.objects, file.warnings, file.seconds);
    if (!options.render.empty()) std::cout << "wrote " << (std::filesystem::path(options.render) / "model.png").string() << "\n";
  }
  return 0;
}

void add_model_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ModelOptions>();
  CLI::App* command = app.add_subcommand("model", "Model the objects of a mesh file as walls, pillars and balls");
  command->add_option("mesh", options->mesh, "mesh file (STL, OBJ, PLY, OFF, glTF, ...)")->required();
  command->add_option("--scale", options->scale, "file units to metres (0.001 for millimetres)");
  command->add_option("--out", options->out, "write the primitives as an rrsim-scene/1 obstacle list (YAML)");
  command->add_flag("--json", options->json, "print a JSON report instead of text");
  command->add_option("--render", options->render, "draw model.png (the primitives with the mesh outlined) into this folder");
  command->add_option("--view", options->views, "comma-separated views of model.png: front,top,side,oblique (default all four)");
  command->callback([options, &exit_code] { exit_code = run_model(*options); });
}

}  // namespace rrsim::cli
