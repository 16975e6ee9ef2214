#include "render_canvas.hpp"

#include "rrsim/kinematics/forward_kinematics.hpp"
#include "rrsim/kinematics/validity.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rrsim::render_detail {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Sub-pixel drawing: OpenCV's `shift` gives anti-aliased shapes 1/16 px precision.
constexpr int kShift = 4;
cv::Point fine(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x() * 16.0)), static_cast<int>(std::lround(p.y() * 16.0))};
}

void thick_segment(cv::Mat& m, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width, const cv::Scalar& c) {
  cv::line(m, fine(a), fine(b), c, std::max(1, static_cast<int>(std::lround(width))), cv::LINE_AA, kShift);
}

void disc(cv::Mat& m, const Eigen::Vector2d& centre, double radius, const cv::Scalar& c, int thickness = cv::FILLED) {
  cv::circle(m, fine(centre), static_cast<int>(std::lround(radius * 16.0)), c, thickness, cv::LINE_AA, kShift);
}

Rgb darker(Rgb c, double amount) { return blend(c, Rgb{0, 0, 0}, amount); }

// The interval of lambda where |a + lambda b| <= c, intersected into [lo, hi].
void clip_linear(double a, double b, double c, double& lo, double& hi) {
  if (std::abs(b) < 1e-12) {
    if (std::abs(a) > c) hi = lo - 1.0;
    return;
  }
  double l0 = (-c - a) / b, l1 = (c - a) / b;
  if (l0 > l1) std::swap(l0, l1);
  lo = std::max(lo, l0);
  hi = std::min(hi, l1);
}

// Length of [lo, hi] inside {lambda : |p + lambda d - centre|^2 <= r^2} in the plane.
double disc_overlap(double pu, double pv, double du, double dv, const Opening& o, double lo, double hi) {
  const double qu = pu - o.at.x(), qv = pv - o.at.y();
  const double A = du * du + dv * dv, B = 2.0 * (qu * du + qv * dv), C = qu * qu + qv * qv - o.half_width * o.half_width;
  if (A < 1e-14) return C <= 0.0 ? hi - lo : 0.0;
  const double disc_ = B * B - 4.0 * A * C;
  if (disc_ <= 0.0) return 0.0;
  const double s = std::sqrt(disc_);
  const double l0 = std::max(lo, (-B - s) / (2.0 * A)), l1 = std::min(hi, (-B + s) / (2.0 * A));
  return std::max(0.0, l1 - l0);
}

// Opacity of a wall along one line of sight p + lambda d: 0 where it passes free (through an
// opening or beside the wall), `solid` where it meets only material, `hidden` where it meets
// material and passes an opening on the way.
double wall_ray(const Wall& w, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double solid, double hidden) {
  const Eigen::Vector3d r = p - w.center;
  const double pu = w.u.dot(r), pv = w.v.dot(r), ps = w.normal.dot(r);
  const double du = w.u.dot(d), dv = w.v.dot(d), ds = w.normal.dot(d);
  double lo = -kInf, hi = kInf;
  clip_linear(ps, ds, 0.5 * w.thickness, lo, hi);
  clip_linear(pu, du, 0.5 * w.size.x(), lo, hi);
  clip_linear(pv, dv, 0.5 * w.size.y(), lo, hi);
  if (!(hi > lo) || !std::isfinite(hi - lo)) return 0.0;
  double open = 0.0;
  for (const Opening& o : w.openings) {
    if (o.type == OpeningType::hole) {
      open += disc_overlap(pu, pv, du, dv, o, lo, hi);
    } else {
      double a = lo, b = hi;
      clip_linear(pu - o.at.x(), du, o.half_width, a, b);
      open += std::max(0.0, b - a);
    }
  }
  const double length = hi - lo;
  if (length - open <= 1e-9) return 0.0;
  return open > 1e-9 ? hidden : solid;
}

void finish_edges(ObstacleLayer& layer, double peak) {
  cv::Mat dilated, eroded;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::dilate(layer.alpha, dilated, kernel);
  cv::erode(layer.alpha, eroded, kernel);
  layer.edge = (dilated - eroded) * (1.0 / std::max(peak, 1e-6));
  cv::threshold(layer.edge, layer.edge, 1.0, 1.0, cv::THRESH_TRUNC);
}

ObstacleLayer wall_layer(const Wall& w, const Projection& pr, const PixelRect& panel, const RenderStyle& style) {
  ObstacleLayer layer;
  layer.alpha = cv::Mat::zeros(panel.height, panel.width, CV_32F);
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c = w.center + ((k & 1) ? 0.5 : -0.5) * w.size.x() * w.u +
                              ((k & 2) ? 0.5 : -0.5) * w.size.y() * w.v + ((k & 4) ? 0.5 : -0.5) * w.thickness * w.normal;
    const Eigen::Vector2d px = pr.to_pixel(c);
    x0 = std::min(x0, px.x()); x1 = std::max(x1, px.x());
    y0 = std::min(y0, px.y()); y1 = std::max(y1, px.y());
  }
  const int ix0 = std::max(panel.x, static_cast<int>(std::floor(x0)) - 1);
  const int ix1 = std::min(panel.x + panel.width, static_cast<int>(std::ceil(x1)) + 2);
  const int iy0 = std::max(panel.y, static_cast<int>(std::floor(y0)) - 1);
  const int iy1 = std::min(panel.y + panel.height, static_cast<int>(std::ceil(y1)) + 2);
  const double hidden = style.hidden_opening_alpha;
  for (int y = iy0; y < iy1; ++y) {
    float* row = layer.alpha.ptr<float>(y - panel.y);
    for (int x = ix0; x < ix1; ++x) {
      double sum = 0.0;  // 3 x 3 samples per pixel for smooth edges
      for (int sy = 0; sy < 3; ++sy) {
        for (int sx = 0; sx < 3; ++sx) {
          const Eigen::Vector3d p = pr.to_world({x + (sx + 0.5) / 3.0, y + (sy + 0.5) / 3.0}, 0.0);
          sum += wall_ray(w, p, pr.toward_viewer, style.wall_alpha, hidden);
        }
      }
      row[x - panel.x] = static_cast<float>(sum / 9.0);
    }
  }
  layer.fill = style.wall;
  layer.outline = OkabeIto::blue;
  layer.depth = pr.depth(w.center);
  finish_edges(layer, style.wall_alpha);
  return layer;
}

ObstacleLayer round_layer(const Obstacle& shape, const Projection& pr, const PixelRect& panel, const RenderStyle& style) {
  ObstacleLayer layer;
  cv::Mat mask = cv::Mat::zeros(panel.height, panel.width, CV_8U);
  const Eigen::Vector2d o(panel.x, panel.y);
  if (const auto* b = std::get_if<Ball>(&shape)) {
    disc(mask, pr.to_pixel(b->center) - o, std::max(3.0, b->radius * pr.scale), cv::Scalar(255));
    layer.fill = OkabeIto::yellow;
    layer.outline = darker(OkabeIto::yellow, 0.45);
    layer.depth = pr.depth(b->center);
  } else if (const auto* p = std::get_if<Pillar>(&shape)) {
    const double half = p->length ? 0.5 * *p->length : 50.0;
    const Eigen::Vector2d a = pr.to_pixel(p->point - half * p->direction) - o;
    const Eigen::Vector2d c = pr.to_pixel(p->point + half * p->direction) - o;
    thick_segment(mask, a, c, std::max(3.0, 2.0 * p->radius * pr.scale), cv::Scalar(255));
    layer.fill = style.pillar;
    layer.outline = darker(style.pillar, 0.4);
    layer.depth = pr.depth(p->point);
  }
  mask.convertTo(layer.alpha, CV_32F, style.obstacle_alpha / 255.0);
  finish_edges(layer, style.obstacle_alpha);
  return layer;
}

void composite(cv::Mat& canvas, const PixelRect& panel, const ObstacleLayer& layer) {
  for (int y = 0; y < panel.height; ++y) {
    const float* a = layer.alpha.ptr<float>(y);
    const float* e = layer.edge.ptr<float>(y);
    cv::Vec3b* row = canvas.ptr<cv::Vec3b>(y + panel.y) + panel.x;
    for (int x = 0; x < panel.width; ++x) {
      if (a[x] <= 0.0f && e[x] <= 0.0f) continue;
      Rgb c{row[x][2], row[x][1], row[x][0]};
      c = blend(c, layer.fill, a[x]);
      c = blend(c, layer.outline, 0.9 * e[x]);
      row[x] = cv::Vec3b(c.b, c.g, c.r);
    }
  }
}

// Whether a point is behind an obstacle as seen by the viewer.
bool behind(const Eigen::Vector3d& p, const Obstacle& shape, const Projection& pr) {
  if (const auto* w = std::get_if<Wall>(&shape)) {
    const double facing = w->normal.dot(pr.toward_viewer);
    if (std::abs(facing) < 1e-9) return false;
    return w->normal.dot(p - w->center) * facing < 0.0;
  }
  if (const auto* b = std::get_if<Ball>(&shape)) return pr.depth(p) < pr.depth(b->center);
  if (const auto* pl = std::get_if<Pillar>(&shape)) {
    const Eigen::Vector3d axis_point = pl->point + pl->direction * pl->direction.dot(p - pl->point);
    return pr.depth(p) < pr.depth(axis_point);
  }
  return false;
}

// The layer slot a point is drawn in: before the nearest layer it is behind.
std::size_t slot_of(const Eigen::Vector3d& p, const Scene& scene, const std::vector<ObstacleLayer>& layers,
                    const Projection& pr) {
  for (std::size_t k = layers.size(); k-- > 0;) {
    if (behind(p, scene.obstacles[layers[k].obstacle].shape, pr)) return k;
  }
  return layers.size();
}

void arrow(cv::Mat& m, const Eigen::Vector2d& a, const Eigen::Vector2d& b, Rgb colour, int thickness) {
  if ((b - a).norm() < 4.0) return;
  cv::arrowedLine(m, fine(a), fine(b), bgr(colour), thickness, cv::LINE_AA, kShift, 12.0 / std::max(12.0, (b - a).norm()));
}

// A mesh obstacle's silhouette (the union of its projected triangles) as a thin outline over
// the picture, so that the mesh and the primitives modeling it can be compared.
void draw_mesh_outlines(cv::Mat& view, const Scene& scene, const Projection& pr, const Eigen::Vector2d& origin,
                        Rgb colour) {
  for (const MeshObstacle& mesh : scene.meshes) {
    if (!mesh.mesh) continue;
    cv::Mat mask = cv::Mat::zeros(view.rows, view.cols, CV_8U);
    for (const auto& t : mesh.mesh->triangles) {
      cv::Point corners[3];
      for (int c = 0; c < 3; ++c) corners[c] = pt(pr.to_pixel(mesh.mesh->vertices[t[c]]) - origin);
      cv::fillConvexPoly(mask, corners, 3, cv::Scalar(255), cv::LINE_8);
    }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
    cv::polylines(view, contours, true, bgr(colour), 1, cv::LINE_AA);
  }
}

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", metres * 1000.0);
  return text;
}

}  // namespace

void place_label(cv::Mat& view, const Eigen::Vector2d& origin, LabelPlacer& placer, const std::string& text,
                 const Eigen::Vector2d& anchor, double gap, Rgb colour, double scale, const RenderStyle& style) {
  const auto box = placer.place(anchor + origin, text_size(text, scale, 1), gap);
  if (box) {
    LabelBox local{box->x0 - origin.x(), box->y0 - origin.y(), box->x1 - origin.x(), box->y1 - origin.y()};
    draw_text(view, text, local, scale, 1, colour, style.background);
  }
}

namespace {

// Each obstacle's name near its top (walls: the middle of the upper edge).
void label_obstacles(cv::Mat& view, const Eigen::Vector2d& origin, const Scene& scene, const Projection& pr,
                     const RenderStyle& style, LabelPlacer& placer, double scale) {
  for (const NamedObstacle& ob : scene.obstacles) {
    Eigen::Vector3d anchor;
    if (const auto* w = std::get_if<Wall>(&ob.shape)) anchor = w->center + 0.5 * w->size.y() * w->v;
    else if (const auto* b = std::get_if<Ball>(&ob.shape)) anchor = b->center + b->radius * pr.up;
    else anchor = std::get<Pillar>(ob.shape).point;
    place_label(view, origin, placer, ob.name, pr.to_pixel(anchor) - origin, 4.0, darker(OkabeIto::blue, 0.3), scale,
                style);
  }
}

}  // namespace

cv::Point pt(const Eigen::Vector2d& p) { return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))}; }

cv::Scalar bgr(Rgb c) { return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)}; }

Image to_image(const cv::Mat& canvas) {
  Image image;
  image.width = canvas.cols;
  image.height = canvas.rows;
  cv::Mat rgb;
  cv::cvtColor(canvas, rgb, cv::COLOR_BGR2RGB);
  image.rgb.assign(rgb.datastart, rgb.dataend);
  return image;
}

Eigen::Vector2d text_size(const std::string& text, double scale, int thickness) {
  int baseline = 0;
  const cv::Size s = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  return {s.width + 2.0, s.height + baseline + 2.0};
}

LabelBox text_box_at(double x, double y, const std::string& text, double scale, int thickness) {
  const Eigen::Vector2d s = text_size(text, scale, thickness);
  return {x, y, x + s.x(), y + s.y()};
}

LabelBox to_box(const PixelRect& r) {
  return {static_cast<double>(r.x), static_cast<double>(r.y), static_cast<double>(r.x + r.width),
          static_cast<double>(r.y + r.height)};
}

void draw_text(cv::Mat& canvas, const std::string& text, const LabelBox& box, double scale, int thickness, Rgb colour,
               std::optional<Rgb> halo) {
  int baseline = 0;
  cv::getTextSize(text, kFont, scale, thickness, &baseline);
  const cv::Point origin(static_cast<int>(std::lround(box.x0 + 1)), static_cast<int>(std::lround(box.y1 - 1 - baseline)));
  if (halo) cv::putText(canvas, text, origin, kFont, scale, bgr(*halo), thickness + 3, cv::LINE_AA);
  cv::putText(canvas, text, origin, kFont, scale, bgr(colour), thickness, cv::LINE_AA);
}

std::vector<ObstacleLayer> obstacle_layers(const Scene& scene, const Projection& projection, const PixelRect& panel,
                                           const RenderStyle& style) {
  std::vector<ObstacleLayer> layers;
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& shape = scene.obstacles[i].shape;
    ObstacleLayer layer = std::holds_alternative<Wall>(shape) ? wall_layer(std::get<Wall>(shape), projection, panel, style)
                                                              : round_layer(shape, projection, panel, style);
    layer.obstacle = i;
    layers.push_back(std::move(layer));
  }
  std::stable_sort(layers.begin(), layers.end(),
                   [](const ObstacleLayer& a, const ObstacleLayer& b) { return a.depth < b.depth; });
  return layers;
}

void draw_configuration(cv::Mat& canvas, const PixelRect& panel, const Scene& scene, const Eigen::VectorXd& q,
                        const Projection& pr, const std::vector<ObstacleLayer>& layers, const RenderStyle& style,
                        LabelPlacer& placer, const ConfigurationParts& parts) {
  const Chain& chain = scene.robot;
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, ws, q);
  cv::Mat view = canvas(cv::Rect(panel.x, panel.y, panel.width, panel.height));
  const Eigen::Vector2d o(panel.x, panel.y);
  auto px = [&](const Eigen::Vector3d& p) { return Eigen::Vector2d(pr.to_pixel(p) - o); };

  // Links split where they cross a wall's mid-plane, so that each piece has one depth slot.
  struct Piece { Eigen::Vector3d a, b; std::size_t slot; };
  std::vector<Piece> pieces;
  for (int i = 0; i <= chain.dof(); ++i) {
    const Eigen::Vector3d a = ws.points[i], b = ws.points[i + 1];
    std::vector<double> cuts{0.0, 1.0};
    for (const NamedObstacle& ob : scene.obstacles) {
      if (const auto* w = std::get_if<Wall>(&ob.shape)) {
        const double sa = w->normal.dot(a - w->center), sb = w->normal.dot(b - w->center);
        if (sa * sb < 0.0) cuts.push_back(sa / (sa - sb));
      }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const Eigen::Vector3d pa = a + cuts[k] * (b - a), pb = a + cuts[k + 1] * (b - a);
      pieces.push_back({pa, pb, slot_of(0.5 * (pa + pb), scene, layers, pr)});
    }
  }
  const double width = std::max(3.0, 2.0 * chain.radius * pr.scale);
  const double joint_radius = std::max(4.0, 0.42 * width);
  const Rgb link_outline = darker(style.link, 0.55);
  for (std::size_t slot = 0; slot <= layers.size(); ++slot) {
    for (const Piece& p : pieces) {
      if (p.slot == slot) thick_segment(view, px(p.a), px(p.b), width + 3.0, bgr(link_outline));
    }
    for (const Piece& p : pieces) {
      if (p.slot == slot) thick_segment(view, px(p.a), px(p.b), width, bgr(style.link));
    }
    if (slot == layers.size() || slot_of(ws.points[0], scene, layers, pr) == slot) {
      const Eigen::Vector2d b = px(ws.points[0]);
      cv::rectangle(view, pt(b - Eigen::Vector2d(width, 0.4 * width)), pt(b + Eigen::Vector2d(width, 0.4 * width)),
                    bgr(style.ink), cv::FILLED, cv::LINE_AA);
    }
    for (int j = 1; j <= chain.dof(); ++j) {
      if (slot_of(ws.points[j], scene, layers, pr) != slot) continue;
      disc(view, px(ws.points[j]), joint_radius + 1.5, bgr(style.background));
      disc(view, px(ws.points[j]), joint_radius, bgr(style.joint));
    }
    if (slot < layers.size()) composite(canvas, panel, layers[slot]);
  }

  draw_mesh_outlines(view, scene, pr, o, style.mesh_outline);

  // Frames: the goal as long light arrows about a ring, the tool as short strong arrows.
  const double tool_arrow = 55.0, goal_arrow = 80.0;
  if (parts.goal && scene.goal) {
    const Eigen::Vector2d g = px(scene.goal->position);
    disc(view, g, 7.0, bgr(style.ink), 2);
    if (scene.goal->rotation) {
      const Rgb colours[3] = {style.axis_x, style.axis_y, style.axis_z};
      for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d tip = scene.goal->position + (goal_arrow / pr.scale) * scene.goal->rotation->col(a);
        arrow(view, g, px(tip), blend(colours[a], style.background, 0.45), 2);
      }
    }
  }
  {
    const Eigen::Vector2d t = px(ws.tool.translation());
    const Rgb colours[3] = {style.axis_x, style.axis_y, style.axis_z};
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d tip = ws.tool.translation() + (tool_arrow / pr.scale) * ws.tool.linear().col(a);
      arrow(view, t, px(tip), colours[a], 3);
    }
  }

  // Joint markers are blocked for labels; joint labels are placed first, nearest their joint.
  for (int j = 1; j <= chain.dof(); ++j) {
    const Eigen::Vector2d c = px(ws.points[j]) + o;
    placer.block({c.x() - joint_radius, c.y() - joint_radius, c.x() + joint_radius, c.y() + joint_radius});
  }
  auto label = [&](const std::string& text, const Eigen::Vector2d& anchor, double gap, Rgb colour, double scale) {
    place_label(view, o, placer, text, anchor, gap, colour, scale, style);
  };
  if (parts.joint_labels) {
    for (int j = 1; j <= chain.dof(); ++j) {
      label("J" + std::to_string(j), px(ws.points[j]), joint_radius + 2.0, style.ink, parts.label_scale);
    }
  }
  if (parts.clearance) {
    KinematicsWorkspace check_ws(chain);
    ValidityOptions options;
    options.require_goal = false;
    options.require_passages = false;
    const ValidityReport report = check_configuration(scene, check_ws, q, options);
    if (report.min_clearance_obstacle >= 0) {
      const ObstacleClearance& c = report.obstacles[static_cast<std::size_t>(report.min_clearance_obstacle)];
      const Eigen::Vector3d p = ws.points[c.link] + c.t * (ws.points[c.link + 1] - ws.points[c.link]);
      const double ring = std::max(chain.radius + c.clearance, chain.radius) * pr.scale + 2.0;
      // A ring only when the clearance is tight enough to matter; a wide one would cover the picture.
      if (c.clearance < 3.0 * chain.radius) disc(view, px(p), ring, bgr(style.clearance), 3);
      label((c.clearance < 0.0 ? "COLLISION " : "min ") + millimetres(c.clearance) + " L" + std::to_string(c.link) + "-" + scene.obstacles[c.obstacle].name,
            px(p), ring + 3.0, darker(style.clearance, 0.35), parts.label_scale);
    }
  }
  if (parts.obstacle_labels) label_obstacles(view, o, scene, pr, style, placer, parts.label_scale);
}

void draw_obstacles(cv::Mat& canvas, const PixelRect& panel, const Scene& scene, const Projection& pr,
                    const std::vector<ObstacleLayer>& layers, const RenderStyle& style, LabelPlacer& placer,
                    double label_scale) {
  cv::Mat view = canvas(cv::Rect(panel.x, panel.y, panel.width, panel.height));
  const Eigen::Vector2d o(panel.x, panel.y);
  for (const ObstacleLayer& layer : layers) composite(canvas, panel, layer);
  draw_mesh_outlines(view, scene, pr, o, style.mesh_outline);
  label_obstacles(view, o, scene, pr, style, placer, label_scale);
}

void draw_panel_frame(cv::Mat& canvas, const PixelRect& panel, const Projection& pr, const std::string& caption,
                      const RenderStyle& style, LabelPlacer& placer, bool ticks) {
  const double small = 0.45;
  const LabelBox cap = text_box_at(panel.x + 8, panel.y + 6, caption, 0.6, 1);
  if (placer.claim(cap)) draw_text(canvas, caption, cap, 0.6, 1, style.ink);
  // Scale bar, bottom right.
  const double length = nice_length(150.0 / pr.scale);
  const double bar = length * pr.scale;
  const Eigen::Vector2d right_end(panel.x + panel.width - 20.0, panel.y + panel.height - 22.0);
  const Eigen::Vector2d left_end = right_end - Eigen::Vector2d(bar, 0.0);
  char text[32];
  std::snprintf(text, sizeof text, "%g m", length);
  const LabelBox bar_box = text_box_at(left_end.x() + 0.5 * bar - 0.5 * text_size(text, small, 1).x(),
                                       right_end.y() - 24.0, text, small, 1);
  if (placer.claim({left_end.x() - 2, bar_box.y0, right_end.x() + 2, right_end.y() + 6})) {
    cv::line(canvas, pt(left_end), pt(right_end), bgr(style.ink), 3, cv::LINE_AA);
    for (const Eigen::Vector2d& e : {left_end, right_end}) {
      cv::line(canvas, pt(e + Eigen::Vector2d(0, -6)), pt(e + Eigen::Vector2d(0, 6)), bgr(style.ink), 2, cv::LINE_AA);
    }
    draw_text(canvas, text, bar_box, small, 1, style.ink);
  }
  const char* names = "xyz";
  auto axis_name = [&](const Eigen::Vector3d& d) {
    int k = 0;
    d.cwiseAbs().maxCoeff(&k);
    return std::string(1, names[k]);
  };
  if (ticks) {
    const double step = nice_length(110.0 / pr.scale);
    const int tick = 7;
    // Along the bottom: the right axis coordinate; along the left: the up axis coordinate.
    const Eigen::Vector3d origin_world = pr.to_world({panel.x, panel.y + panel.height}, 0.0);
    const double r0 = pr.right.dot(origin_world), r1 = r0 + panel.width / pr.scale;
    for (double v = std::ceil(r0 / step) * step; v < r1; v += step) {
      const double x = pr.offset.x() + pr.scale * v;
      const int yb = panel.y + panel.height;
      cv::line(canvas, {static_cast<int>(std::lround(x)), yb - tick}, {static_cast<int>(std::lround(x)), yb - 1},
               bgr(style.ink), 1, cv::LINE_AA);
      std::snprintf(text, sizeof text, "%.2f", std::abs(v) < 1e-9 ? 0.0 : v);
      const LabelBox b = text_box_at(x - 0.5 * text_size(text, small, 1).x(), yb - tick - 18.0, text, small, 1);
      if (b.x0 > panel.x + 2 && b.x1 < panel.x + panel.width - 2 && placer.claim(b)) {
        draw_text(canvas, text, b, small, 1, style.ink, style.panel_background);
      }
    }
    const double u0 = pr.up.dot(origin_world), u1 = u0 + panel.height / pr.scale;
    for (double v = std::ceil(u0 / step) * step; v < u1; v += step) {
      const double y = pr.offset.y() - pr.scale * v;
      cv::line(canvas, {panel.x, static_cast<int>(std::lround(y))}, {panel.x + tick, static_cast<int>(std::lround(y))},
               bgr(style.ink), 1, cv::LINE_AA);
      std::snprintf(text, sizeof text, "%.2f", std::abs(v) < 1e-9 ? 0.0 : v);
      const LabelBox b = text_box_at(panel.x + tick + 3.0, y - 9.0, text, small, 1);
      if (b.y0 > panel.y + 30 && b.y1 < panel.y + panel.height - 30 && placer.claim(b)) {
        draw_text(canvas, text, b, small, 1, style.ink, style.panel_background);
      }
    }
    const std::string right_name = axis_name(pr.right) + " [m] ->", up_name = axis_name(pr.up) + " [m]";
    const LabelBox rb = text_box_at(panel.x + panel.width - text_size(right_name, 0.5, 1).x() - 20.0,
                                    panel.y + panel.height - 70.0, right_name, 0.5, 1);
    if (placer.claim(rb)) draw_text(canvas, right_name, rb, 0.5, 1, style.ink, style.panel_background);
    const LabelBox ub = text_box_at(panel.x + 12.0, panel.y + 32.0, up_name + " ^", 0.5, 1);
    if (placer.claim(ub)) draw_text(canvas, up_name + " ^", ub, 0.5, 1, style.ink, style.panel_background);
  } else {
    // A world triad at the bottom left.
    const Eigen::Vector2d base(panel.x + 60.0, panel.y + panel.height - 60.0);
    const Rgb colours[3] = {style.axis_x, style.axis_y, style.axis_z};
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
      const Eigen::Vector2d tip = base + 40.0 * Eigen::Vector2d(pr.right.dot(e), -pr.up.dot(e));
      arrow(canvas, base, tip, colours[a], 2);
      const std::string name(1, names[a]);
      const auto b = placer.place(tip, text_size(name, 0.5, 1), 3.0);
      if (b) draw_text(canvas, name, *b, 0.5, 1, colours[a]);
    }
  }
  cv::rectangle(canvas, cv::Rect(panel.x, panel.y, panel.width, panel.height), bgr(style.ink), 1, cv::LINE_AA);
}

Bounds3 scene_bounds(const Scene& scene, const std::vector<Eigen::VectorXd>& qs) {
  Bounds3 b = obstacle_bounds(scene);
  KinematicsWorkspace ws(scene.robot);
  for (const Eigen::VectorXd& q : qs) {
    forward_kinematics(scene.robot, ws, q);
    for (const Eigen::Vector3d& p : ws.points) b.add(p, scene.robot.radius);
  }
  if (scene.goal) b.add(scene.goal->position, 0.05);
  return b;
}

Bounds3 obstacle_bounds(const Scene& scene) {
  Bounds3 b;
  for (const MeshObstacle& mesh : scene.meshes) {
    if (!mesh.mesh) continue;
    for (const Eigen::Vector3d& v : mesh.mesh->vertices) b.add(v, 0.0);
  }
  for (const NamedObstacle& ob : scene.obstacles) {
    if (const auto* ball = std::get_if<Ball>(&ob.shape)) {
      b.add(ball->center, ball->radius);
    } else if (const auto* p = std::get_if<Pillar>(&ob.shape)) {
      if (p->length) {
        b.add(p->point + 0.5 * *p->length * p->direction, p->radius);
        b.add(p->point - 0.5 * *p->length * p->direction, p->radius);
      } else {
        b.add(p->point, p->radius);
      }
    } else {
      const Wall& w = std::get<Wall>(ob.shape);
      for (int k = 0; k < 8; ++k) {
        b.add(w.center + ((k & 1) ? 0.5 : -0.5) * w.size.x() * w.u + ((k & 2) ? 0.5 : -0.5) * w.size.y() * w.v +
              ((k & 4) ? 0.5 : -0.5) * w.thickness * w.normal);
      }
    }
  }
  return b;
}

}  // namespace rrsim::render_detail
