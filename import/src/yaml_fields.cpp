#include "yaml_fields.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>

#include "rrsim/kinematics/chain.hpp"

namespace rrsim::detail {
namespace {

constexpr std::size_t kMaxShownCharacters = 40;

std::string join(std::initializer_list<std::string_view> words, std::string_view separator) {
  std::string out;
  for (std::string_view word : words) {
    if (!out.empty()) out += separator;
    out += word;
  }
  return out;
}

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Levenshtein distance, to suggest the key a typo meant.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// yaml-cpp tags a quoted scalar "!" and a plain one "?"; only plain (or explicitly numeric)
// scalars are numbers, so that "0.5" in quotes is reported as the string it is.
bool is_numeric_scalar(const YAML::Node& node) {
  if (!node.IsScalar()) return false;
  const std::string& tag = node.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:int";
}

bool is_yaml_special_float(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  const std::string word = lower(text);
  return word == ".inf" || word == ".nan";
}

std::size_t count_digits(std::string_view text, std::size_t from) {
  std::size_t i = from;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  return i - from;
}

// Decimal notation only: [+-] digits [. digits] [(e|E) [+-] digits], at least one mantissa digit.
bool is_decimal(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = count_digits(text, i);
  i += mantissa;
  if (i < text.size() && text[i] == '.') {
    ++i;
    const std::size_t fraction = count_digits(text, i);
    i += fraction;
    mantissa += fraction;
  }
  if (mantissa == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    const std::size_t exponent = count_digits(text, i);
    if (exponent == 0) return false;
    i += exponent;
  }
  return i == text.size();
}

bool is_integer_text(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  const std::size_t digits = count_digits(text, i);
  return digits > 0 && i + digits == text.size();
}

std::string_view without_plus(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  return text;
}

std::string unit_suffix(std::string_view unit) {
  std::string suffix;
  if (!unit.empty()) suffix.append(" ").append(unit);
  return suffix;
}

// `what` says what was expected ("a number > 0 m"), for the message when there is no number at all.
double read_number(const Field& field, const std::string& what) {
  const YAML::Node& node = field.node();
  if (!is_numeric_scalar(node)) field.expected(what);
  const std::string& written = node.Scalar();
  if (is_yaml_special_float(written)) field.expected("a finite number");
  if (!is_decimal(written)) field.expected(what);
  const std::string_view digits = without_plus(written);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range || std::abs(value) > kMaxMagnitude) {
    field.expected("a number of magnitude at most 1e6");
  }
  if (error != std::errc() || end != digits.data() + digits.size()) field.expected(what);
  return value;
}

}  // namespace

Field::Field(YAML::Node node, const std::filesystem::path& file, std::string path, int line, bool missing)
    : node_(std::move(node)), file_(&file), path_(std::move(path)), line_(line), missing_(missing) {}

Field Field::member(std::string_view key, YAML::Node node, int line, bool missing) const {
  std::string path = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  return Field(std::move(node), *file_, std::move(path), line, missing);
}

std::vector<Field> Field::items(std::string_view expected_what) const {
  if (!node_.IsSequence()) expected(expected_what);
  std::vector<Field> out;
  out.reserve(node_.size());
  std::size_t i = 0;
  for (const YAML::Node& item : node_) {
    out.emplace_back(item, *file_, path_ + "[" + std::to_string(i) + "]", line_of(item, line_));
    ++i;
  }
  return out;
}

void Field::fail(const std::string& message) const { throw InputError(*file_, line_, path_, message); }

void Field::expected(std::string_view what) const {
  fail("expected " + std::string(what) + ", found " + describe(*this));
}

std::string describe(const Field& field) {
  if (field.missing()) return "nothing (the field is missing)";
  const YAML::Node& node = field.node();
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "nothing (null)";
    case YAML::NodeType::Sequence:
      return node.size() == 1 ? "a list of 1 item" : "a list of " + std::to_string(node.size()) + " items";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      break;
  }
  std::string shown = node.Scalar();
  if (shown.size() > kMaxShownCharacters) shown = shown.substr(0, kMaxShownCharacters) + "...";
  const bool numeric = is_decimal(node.Scalar()) || is_yaml_special_float(node.Scalar());
  if (!is_numeric_scalar(node) || !numeric) return "the string \"" + shown + "\"";
  return shown;
}

int line_of(const YAML::Node& node, int fallback) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? fallback : mark.line + 1;
}

Mapping::Mapping(const Field& field, std::string_view what) : field_(field) {
  if (!field.node().IsMap()) field.expected(what);
  for (const auto& pair : field.node()) {
    const int key_line = line_of(pair.first, field.line());
    if (!pair.first.IsScalar()) {
      Field(pair.first, field.file(), field.path(), key_line).expected("a field name");
    }
    const std::string& key = pair.first.Scalar();
    const auto earlier = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
    if (earlier != entries_.end()) {
      field.member(key, pair.second, key_line)
          .fail("duplicate key '" + key + "' (first given at line " + std::to_string(earlier->key_line) + ")");
    }
    entries_.push_back({key, key_line, pair.second});
  }
}

void Mapping::allow_only(std::initializer_list<std::string_view> allowed, std::string_view note) const {
  for (const Entry& entry : entries_) {
    if (std::find(allowed.begin(), allowed.end(), entry.key) != allowed.end()) continue;
    std::string message = "unknown field '" + entry.key + "'";
    if (!note.empty()) message = "field '" + entry.key + "' " + std::string(note);
    std::string_view nearest;
    std::size_t best = 3;  // suggest only keys within two edits
    for (std::string_view key : allowed) {
      const std::size_t d = edit_distance(lower(entry.key), lower(key));
      if (d < best && d < key.size()) {
        best = d;
        nearest = key;
      }
    }
    if (note.empty() && !nearest.empty()) message += " (did you mean '" + std::string(nearest) + "'?)";
    message += "; expected one of: " + join(allowed, ", ");
    field_.member(entry.key, entry.value, entry.key_line).fail(message);
  }
}

Field Mapping::get(std::string_view key) const {
  const auto entry = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (entry == entries_.end()) {
    // A missing field has no line of its own; a nested one is reported at its mapping.
    return field_.member(key, YAML::Node(), field_.path().empty() ? 0 : field_.line(), true);
  }
  return field_.member(key, entry->value, entry->key_line);
}

std::optional<Field> Mapping::find(std::string_view key) const {
  Field field = get(key);
  if (field.absent()) return std::nullopt;
  return field;
}

std::string text(const Field& field) {
  if (!field.node().IsScalar()) field.expected("text");
  return field.node().Scalar();
}

double number(const Field& field) { return read_number(field, "a number"); }

double positive(const Field& field, std::string_view unit) {
  const std::string what = "a number > 0" + unit_suffix(unit);
  const double value = read_number(field, what);
  if (!(value > 0.0)) field.expected(what);
  return value;
}

double non_negative(const Field& field, std::string_view unit) {
  const std::string what = "a number >= 0" + unit_suffix(unit);
  const double value = read_number(field, what);
  if (!(value >= 0.0)) field.expected(what);
  return value;
}

long integer(const Field& field, long lower_bound, long upper_bound) {
  const std::string range = "an integer from " + std::to_string(lower_bound) + " to " + std::to_string(upper_bound);
  const YAML::Node& node = field.node();
  if (!is_numeric_scalar(node) || !is_integer_text(node.Scalar())) field.expected(range);
  const std::string_view digits = without_plus(node.Scalar());
  long value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || value < lower_bound || value > upper_bound) field.expected(range);
  return value;
}

std::vector<double> numbers(const Field& field) {
  std::vector<double> out;
  for (const Field& item : field.items("a list of numbers")) out.push_back(number(item));
  return out;
}

Eigen::Vector2d vector2(const Field& field) {
  if (!field.node().IsSequence() || field.node().size() != 2) field.expected("a list of 2 numbers");
  const std::vector<double> v = numbers(field);
  return {v[0], v[1]};
}

Eigen::Vector3d vector3(const Field& field) {
  if (!field.node().IsSequence() || field.node().size() != 3) field.expected("a list of 3 numbers");
  const std::vector<double> v = numbers(field);
  return {v[0], v[1], v[2]};
}

std::string choice(const Field& field, std::initializer_list<std::string_view> choices) {
  const std::string expected_what = "one of " + join(choices, ", ");
  if (!field.node().IsScalar()) field.expected(expected_what);
  const std::string value = field.node().Scalar();
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    field.fail("expected " + expected_what + ", found '" + value + "'");
  }
  return value;
}

Eigen::Matrix3d rotation_from_rpy_degrees(const Field& field) {
  return rpy_to_rotation(vector3(field) * kRadiansPerDegree);
}

Eigen::Isometry3d pose(const Field& field) {
  const Mapping mapping(field, "a mapping {position: [x, y, z], rpy: [r, p, y]}");
  mapping.allow_only({"position", "rpy"});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (const auto position = mapping.find("position")) X.translation() = vector3(*position);
  if (const auto rpy = mapping.find("rpy")) X.linear() = rotation_from_rpy_degrees(*rpy);
  return X;
}

std::filesystem::path existing_file(const Field& field, const std::filesystem::path& folder) {
  const std::string name = field.node().IsScalar() ? field.node().Scalar() : std::string();
  if (name.empty()) field.expected("a file name");
  std::filesystem::path path(name);
  if (path.is_relative()) path = (folder / path).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    const bool exists = std::filesystem::exists(path, error);
    field.fail("expected an existing file, found '" + name + "' (" +
               (exists ? "not a regular file: " : "no such file: ") + path.string() + ")");
  }
  if (!std::ifstream(path).good()) field.fail("cannot read the file '" + name + "' (" + path.string() + ")");
  return path;
}

}  // namespace rrsim::detail
