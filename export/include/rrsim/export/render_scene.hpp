#pragma once
/// @file
/// The projection sheet of a scene and one configuration (scene.png): the chosen views
/// drawn to scale, links as capsules of their true radius, joints J1..Jn, tool and goal
/// frames, walls with their openings cut out where the line of sight passes free, balls,
/// pillars, the tightest clearance, a legend and the annotations of the solve.

#include "rrsim/export/render_image.hpp"
#include "rrsim/export/render_labels.hpp"
#include "rrsim/export/render_projection.hpp"
#include "rrsim/export/render_style.hpp"
#include "rrsim/kinematics/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rrsim {

/// What the sheet says about where the configuration came from.
struct ConfigurationNotes {
  std::string source = "start configuration";  ///< e.g. "solution 1 of 3"
  std::string method;                           ///< e.g. "semi-analytic"; empty: not solved
  std::optional<int> iterations;
  std::optional<double> solve_us;
  /// Lines written under those, e.g. why a path stopped there; with remarks and no method the
  /// sheet has no method line (the configuration is not meant as a solution).
  std::vector<std::string> remarks;
};

/// One view of a sheet and where it is.
struct SheetPanel {
  View view = View::front;
  Projection projection;
  PixelRect rect;
};

/// The rendered sheet and its layout (for tests and callers that annotate further).
struct SceneSheet {
  Image image;
  std::vector<SheetPanel> panels;
  std::vector<LabelBox> labels;  ///< every text box drawn, none overlapping another
};

/// Draws `q` (radians, size n) in `scene` in each of `views` (1 to 4, in a 2 x 2 grid).
/// Throws std::invalid_argument when q does not fit the robot or views is empty.
SceneSheet render_scene_sheet(const Scene& scene, const Eigen::VectorXd& q, const ConfigurationNotes& notes,
                              const std::vector<View>& views, const RenderStyle& style = {});

}  // namespace rrsim
