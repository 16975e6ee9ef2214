#pragma once
/// @file
/// Reading typed values out of yaml-cpp nodes, each failure an InputError that names
/// the file, the 1-based line and the dotted field path, and says what was expected
/// and what was found. Private to the import layer: yaml-cpp stays inside it.

#include "rrsim/geometry/number_text.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rrsim/import/input_error.hpp"

namespace rrsim::detail {

/// Largest magnitude any number in a file may have (metres, degrees or a plain factor):
/// beyond it a value is a typo or a unit mistake, and squaring it would lose all precision.
inline constexpr double kMaxMagnitude = 1e6;

/// Radians per degree, as Python's math.radians uses it, so that rrcheck reads the same angles.
inline constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

/// A node together with where it sits: the file, the 1-based line and the dotted field path.
class Field {
 public:
  /// `line` is 1-based, 0 when unknown; a missing field is a null node that knows it is missing.
  Field(YAML::Node node, const std::filesystem::path& file, std::string path, int line, bool missing = false);

  const YAML::Node& node() const { return node_; }
  const std::filesystem::path& file() const { return *file_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  /// True when the key is absent from its mapping.
  bool missing() const { return missing_; }
  /// True when the key is absent or its value is null (`~`, or nothing after the colon).
  bool absent() const { return missing_ || node_.IsNull(); }

  /// The field `path.key` (or `key` at the top level) for `node`, seen at `line`.
  Field member(std::string_view key, YAML::Node node, int line, bool missing = false) const;
  /// The items of a list, as fields `path[i]`. Throws unless the node is a list.
  std::vector<Field> items(std::string_view expected = "a list") const;

  /// Throws InputError at this field.
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws "expected WHAT, found <what the node holds>".
  [[noreturn]] void expected(std::string_view what) const;

 private:
  YAML::Node node_;
  const std::filesystem::path* file_;
  std::string path_;
  int line_;
  bool missing_;
};

/// What a node holds, for "found ..." in messages: the scalar as written, "a list of 3 items", ...
std::string describe(const Field& field);

/// The 1-based line of a node, or `fallback` when the parser gave it no position.
int line_of(const YAML::Node& node, int fallback);

/// A mapping's entries by key, with the line of each key, rejecting duplicate keys.
class Mapping {
 public:
  /// Throws unless `field` is a mapping with distinct scalar keys; `what` names it in the error.
  explicit Mapping(const Field& field, std::string_view what = "a mapping");

  const Field& field() const { return field_; }
  /// Throws at the first key not in `allowed`, suggesting the nearest allowed key.
  /// `note` (may be empty) says why a key that is valid elsewhere is not allowed here.
  void allow_only(std::initializer_list<std::string_view> allowed, std::string_view note = {}) const;
  /// The field for `key`: a missing() field when absent (the readers then say it is missing).
  Field get(std::string_view key) const;
  /// The field for `key`, or nothing when absent or null.
  std::optional<Field> find(std::string_view key) const;

 private:
  struct Entry {
    std::string key;
    int key_line;
    YAML::Node value;
  };
  Field field_;
  std::vector<Entry> entries_;
};

/// A scalar as text (numbers are accepted as text: a name such as 12 is "12").
std::string text(const Field& field);
/// A finite number with |x| <= kMaxMagnitude; rejects quoted strings, lists, maps, NaN and infinities.
double number(const Field& field);
/// A number > 0; `unit` ("m", "deg", ...) is for the message, may be empty.
double positive(const Field& field, std::string_view unit);
/// A number >= 0.
double non_negative(const Field& field, std::string_view unit);
/// An integer written as digits, within [lower, upper].
long integer(const Field& field, long lower, long upper);
/// A list of numbers, each read with number().
std::vector<double> numbers(const Field& field);
/// A list of exactly two numbers.
Eigen::Vector2d vector2(const Field& field);
/// A list of exactly three numbers.
Eigen::Vector3d vector3(const Field& field);
/// One of `choices`, as written.
std::string choice(const Field& field, std::initializer_list<std::string_view> choices);

/// Roll-pitch-yaw in degrees (3 numbers) as the rotation R = Rz(y) Ry(p) Rx(r).
Eigen::Matrix3d rotation_from_rpy_degrees(const Field& field);
/// A pose {position: 3 numbers (m), rpy: 3 numbers (deg)}, each optional (zero).
Eigen::Isometry3d pose(const Field& field);
/// A file name, relative to `folder` unless absolute, that must name an existing regular file.
std::filesystem::path existing_file(const Field& field, const std::filesystem::path& folder);

}  // namespace rrsim::detail
