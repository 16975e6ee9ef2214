#include "scene_obstacles.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rrsim::detail {
namespace {

// Shorter vectors are taken for zero, as rrcheck does.
constexpr double kZeroLength = 1e-12;
// An "up" hint within this angle (radians) of the normal gives no usable in-plane direction.
constexpr double kParallelSine = 1e-9;

Vec3 unit_direction(const Field& field, std::string_view what) {
  const Vec3 v = vector3(field);
  if (v.norm() < kZeroLength) field.fail("expected a non-zero " + std::string(what) + ", found " + format_vector(v));
  return v.normalized();
}

Ball read_ball(const Mapping& m) {
  m.allow_only({"name", "type", "center", "radius"});
  Ball ball;
  ball.center = vector3(m.get("center"));
  if (const auto radius = m.find("radius")) ball.radius = non_negative(*radius, "m");
  return ball;
}

Pillar read_pillar(const Mapping& m) {
  m.allow_only({"name", "type", "point", "direction", "radius", "length"});
  Pillar pillar;
  pillar.point = vector3(m.get("point"));
  pillar.direction = unit_direction(m.get("direction"), "direction");
  if (const auto radius = m.find("radius")) pillar.radius = non_negative(*radius, "m");
  if (const auto length = m.find("length")) pillar.length = positive(*length, "m");
  return pillar;
}

std::string describe_opening(const Opening& o) {
  if (o.type == OpeningType::hole) {
    return "hole at " + format_vector(o.at) + " with radius " + format_number(o.half_width) + " m";
  }
  return "gap at u = " + format_number(o.at.x()) + " with width " + format_number(2.0 * o.half_width) + " m";
}

// Strictly inside: the wall keeps material all round a hole, and on both sides of a gap.
void check_inside(const Field& field, const Opening& o, const Vec2& size) {
  const double half_w = size.x() / 2.0;
  const double half_h = size.y() / 2.0;
  if (o.type == OpeningType::hole) {
    if (std::abs(o.at.x()) + o.half_width < half_w && std::abs(o.at.y()) + o.half_width < half_h) return;
    field.fail("the " + describe_opening(o) + " does not fit strictly inside the wall of size " + format_vector(size) +
               " m: expected |u| + radius < " + format_number(half_w) + " m and |v| + radius < " +
               format_number(half_h) + " m");
  }
  if (std::abs(o.at.x()) + o.half_width < half_w) return;
  field.fail("the " + describe_opening(o) + " does not fit strictly inside the wall of size " + format_vector(size) +
             " m: expected |u| + width/2 < " + format_number(half_w) + " m");
}

// Openings that touch count as overlapping: the wall between them would have no material.
void check_apart(const Field& field, const Opening& a, const std::string& a_name, const Opening& b) {
  double distance = 0.0;
  const double needed = a.half_width + b.half_width;
  std::string what;
  if (a.type == OpeningType::hole && b.type == OpeningType::hole) {
    distance = (a.at - b.at).norm();
    what = "their centres are " + format_number(distance) + " m apart, expected more than the sum of the radii ";
  } else if (a.type == OpeningType::gap && b.type == OpeningType::gap) {
    distance = std::abs(a.at.x() - b.at.x());
    what = "their centre lines are " + format_number(distance) +
           " m apart, expected more than the sum of the half widths ";
  } else {
    distance = std::abs(a.at.x() - b.at.x());
    what = "the hole's centre is " + format_number(distance) +
           " m from the gap's centre line, expected more than radius + half width ";
  }
  if (distance > needed) return;
  field.fail("the " + describe_opening(b) + " overlaps " + a_name + " (the " + describe_opening(a) + "): " + what +
             format_number(needed) + " m");
}

Opening read_opening(const Field& field) {
  const Mapping m(field, "a mapping {type: hole | gap, at, radius | width}");
  Opening o;
  const std::string type = choice(m.get("type"), {"hole", "gap"});
  if (type == "hole") {
    m.allow_only({"type", "at", "radius"});
    o.type = OpeningType::hole;
    if (const auto at = m.find("at")) o.at = vector2(*at);
    o.half_width = positive(m.get("radius"), "m");
    return o;
  }
  m.allow_only({"type", "at", "width"});
  o.type = OpeningType::gap;
  if (const auto at = m.find("at")) {
    // A gap runs the whole height of the wall, so only u matters: `at` is u alone, [u] or [u, v].
    if (at->node().IsScalar()) {
      o.at.x() = number(*at);
    } else {
      const std::vector<double> uv = numbers(*at);
      if (uv.empty() || uv.size() > 2) at->expected("u, [u] or [u, v]");
      o.at.x() = uv[0];
      if (uv.size() == 2) o.at.y() = uv[1];
    }
  }
  o.half_width = positive(m.get("width"), "m") / 2.0;
  return o;
}

std::vector<Opening> read_openings(const Field& list, const Vec2& size) {
  std::vector<Opening> openings;
  const std::vector<Field> items = list.items("a list of openings");
  for (std::size_t j = 0; j < items.size(); ++j) {
    const Opening o = read_opening(items[j]);
    check_inside(items[j], o, size);
    for (std::size_t i = 0; i < j; ++i) check_apart(items[j], openings[i], "openings[" + std::to_string(i) + "]", o);
    openings.push_back(o);
  }
  return openings;
}

WallModel read_model(const Mapping& m) {
  const auto model = m.find("model");
  if (!model) return WallModel::automatic;
  const std::string value = choice(*model, {"thin", "thick", "auto"});
  if (value == "thin") return WallModel::thin;
  if (value == "thick") return WallModel::thick;
  return WallModel::automatic;
}

Wall read_wall(const Mapping& m, const std::string& type) {
  const std::string_view own = type == "hole" ? "radius" : type == "gap" ? "width" : "openings";
  m.allow_only({"name", "type", "center", "normal", "up", "thickness", "size", "model", own});
  const Vec3 center = vector3(m.get("center"));
  const Vec3 normal = unit_direction(m.get("normal"), "normal");
  std::optional<Vec3> up;
  if (const auto up_field = m.find("up")) {
    up = vector3(*up_field);
    if (up->norm() < kZeroLength) up_field->fail("expected a non-zero up direction, found " + format_vector(*up));
    if ((*up - normal * up->dot(normal)).norm() <= kParallelSine * up->norm()) {
      up_field->fail("expected an up direction not parallel to the normal " + format_vector(normal) + ", found " +
                     format_vector(*up));
    }
  }
  const double thickness = positive(m.get("thickness"), "m");
  Vec2 size = Vec2::Ones();
  if (const auto size_field = m.find("size")) {
    size = vector2(*size_field);
    if (!(size.x() > 0.0 && size.y() > 0.0)) {
      size_field->fail("expected [width, height] both > 0 m, found " + format_vector(size));
    }
  }
  const WallModel model = read_model(m);

  std::vector<Opening> openings;
  if (type == "wall") {
    if (const auto list = m.find("openings")) openings = read_openings(*list, size);
  } else {
    const Field own_field = m.get(own);
    Opening o;
    o.type = type == "hole" ? OpeningType::hole : OpeningType::gap;
    const double value = positive(own_field, "m");
    o.half_width = type == "hole" ? value : value / 2.0;
    check_inside(own_field, o, size);
    openings.push_back(o);
  }
  try {
    return make_wall(center, normal, up, thickness, size, std::move(openings), model);
  } catch (const std::invalid_argument& error) {
    m.field().fail(error.what());
  }
}

MeshObstacle read_mesh(const Mapping& m, const std::string& name, const std::filesystem::path& folder) {
  m.allow_only({"name", "type", "file", "scale", "pose"});
  MeshObstacle mesh;
  mesh.name = name;
  mesh.file = existing_file(m.get("file"), folder);
  if (const auto scale = m.find("scale")) mesh.scale = positive(*scale, "");
  if (const auto pose_field = m.find("pose")) mesh.pose = pose(*pose_field);
  return mesh;
}

struct NameUse {
  std::string name;
  std::string field;
  int line;
};

std::string read_name(const Mapping& m, std::size_t index, const std::vector<NameUse>& used) {
  const auto field = m.find("name");
  std::string name = field ? text(*field) : "obstacle" + std::to_string(index);
  if (name.empty()) field->expected("a non-empty name");
  for (const NameUse& use : used) {
    if (use.name != name) continue;
    const std::string where = use.field + " (line " + std::to_string(use.line) + ")";
    if (field) field->fail("duplicate name '" + name + "', already used by " + where);
    m.field().fail("the default name '" + name + "' of this unnamed obstacle is already used by " + where +
                   "; give it a name");
  }
  return name;
}

}  // namespace

SceneObstacles read_obstacles(const Field& list, const std::filesystem::path& folder) {
  SceneObstacles out;
  std::vector<NameUse> used;
  const std::vector<Field> items = list.items("a list of obstacles");
  for (std::size_t k = 0; k < items.size(); ++k) {
    const Mapping m(items[k], "a mapping with the obstacle's type and its fields");
    const std::string type = choice(m.get("type"), {"ball", "pillar", "hole", "gap", "wall", "mesh"});
    std::string name = read_name(m, k, used);
    used.push_back({name, items[k].path(), items[k].line()});
    if (type == "mesh") {
      out.meshes.push_back(read_mesh(m, name, folder));
    } else if (type == "ball") {
      out.solids.push_back({std::move(name), read_ball(m)});
    } else if (type == "pillar") {
      out.solids.push_back({std::move(name), read_pillar(m)});
    } else {
      out.solids.push_back({std::move(name), read_wall(m, type)});
    }
  }
  return out;
}

}  // namespace rrsim::detail
