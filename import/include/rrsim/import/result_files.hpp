#pragma once
/// @file
/// Reads rrsim's own result files back: `rrsim-solutions/1` (spec section 3) and
/// `rrsim-path/1` (spec section 4), validated against the robot they belong to.

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rrsim {

/// One solution of a solutions file.
struct SolutionRecord {
  Eigen::VectorXd q;  ///< radians
  std::optional<double> position_error, orientation_error, min_clearance;
  std::optional<int> iterations;
  std::string branch;
};

/// A `rrsim-solutions/1` document.
struct SolutionsFile {
  std::string scene;
  std::vector<SolutionRecord> solutions;
  std::string method;                  ///< stats.method, may be empty
  std::optional<double> solve_us;      ///< stats.solve_us
  std::optional<int> iterations;       ///< stats.iterations
  std::string failure;
};

/// Reads a solutions file whose every q must have `dof` angles. Throws InputError naming the
/// file and field (missing file, not JSON, wrong format tag, a q of the wrong length, ...).
SolutionsFile read_solutions_file(const std::filesystem::path& file, int dof);

/// An event of a path: something that happened when waypoint `index` was reached.
struct PathFileEvent {
  std::size_t index = 0;
  std::string text;
};

/// A `rrsim-path/1` document.
struct PathFile {
  std::string scene;
  std::string method;
  std::vector<double> t;             ///< seconds, non-decreasing
  std::vector<Eigen::VectorXd> q;    ///< radians, one per t
  std::vector<PathFileEvent> events; ///< indices into the waypoints, in order
  std::optional<double> min_clearance;
};

/// Reads a path file whose every q must have `dof` angles. Throws InputError naming the file
/// and field (wrong format tag, no waypoints, t decreasing, an event index out of range, ...).
PathFile read_path_file(const std::filesystem::path& file, int dof);

}  // namespace rrsim
