#pragma once
/// @file
/// The convergence plot in the manner of the paper's Fig. 11 (convergence.png): the
/// largest residual against iteration on a log scale, one curve per method.

#include "rrsim/export/render_image.hpp"
#include "rrsim/export/render_projection.hpp"
#include "rrsim/export/render_style.hpp"

#include <string>
#include <vector>

namespace rrsim {

/// One method's residuals, iteration 0 (the initial value) first.
struct ConvergenceCurve {
  std::string method;        ///< "semi-analytic", "Newton", ...
  std::vector<double> residuals;
  bool converged = false;
  double solve_us = 0.0;
  Rgb colour = OkabeIto::blue;
};

/// The plot and its axes.
struct ConvergencePlot {
  Image image;
  PixelRect area;          ///< the plotting area
  int max_iteration = 1;   ///< right end of the iteration axis
  double log10_min = -12;  ///< bottom of the residual axis
  double log10_max = 0;    ///< top of the residual axis
  /// Pixel of (iteration, residual) in the plotting area.
  Eigen::Vector2d to_pixel(double iteration, double residual) const;
};

/// Draws the curves with a dashed line at `tolerance`; a curve that did not converge says
/// so in the legend and ends where it stopped. Throws std::invalid_argument with no curve.
ConvergencePlot render_convergence_plot(const std::string& title, const std::vector<ConvergenceCurve>& curves,
                                        double tolerance, const RenderStyle& style = {});

}  // namespace rrsim
