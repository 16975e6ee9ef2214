#pragma once
/// @file
/// The model sheet of a mesh (model.png, `rrsim model --render DIR`): the primitives modeling
/// the mesh drawn as in the scene sheet, each with its name, the mesh's own silhouette outlined
/// over them, in the chosen views to one scale, and a text column with the modeling report.

#include "rrsim/export/render_scene.hpp"

#include <string>
#include <vector>

namespace rrsim {

/// Draws the obstacles and mesh obstacles of `scene` (its robot is not drawn) in each of
/// `views` (1 to 4) with `title` above and `report` (one paragraph per entry) beside.
/// Throws std::invalid_argument when views is empty or has more than 4 entries.
SceneSheet render_model_sheet(const Scene& scene, const std::string& title, const std::vector<std::string>& report,
                              const std::vector<View>& views, const RenderStyle& style = {});

}  // namespace rrsim
