#include "rrsim/import/result_files.hpp"

#include "rrsim/import/input_error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace rrsim {
namespace {

using nlohmann::json;

json read_document(const std::filesystem::path& file, const std::string& format) {
  std::ifstream in(file);
  if (!in) throw InputError(file, 0, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  json doc;
  try {
    doc = json::parse(text.str());
  } catch (const json::parse_error& error) {
    throw InputError(file, 0, "", std::string("not valid JSON: ") + error.what());
  }
  if (!doc.is_object()) throw InputError(file, 0, "", "expected a JSON object");
  if (!doc.contains("format") || !doc["format"].is_string() || doc["format"].get<std::string>() != format) {
    throw InputError(file, 0, "format", "expected \"" + format + "\", got " +
                                            (doc.contains("format") ? doc["format"].dump() : std::string("nothing")));
  }
  return doc;
}

double number(const std::filesystem::path& file, const json& value, const std::string& field) {
  if (!value.is_number()) throw InputError(file, 0, field, "expected a number, got " + value.dump());
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(file, 0, field, "expected a finite number");
  return x;
}

std::optional<double> optional_number(const std::filesystem::path& file, const json& object, const std::string& key,
                                      const std::string& field) {
  if (!object.contains(key) || object[key].is_null()) return std::nullopt;
  return number(file, object[key], field + "." + key);
}

std::string optional_string(const json& object, const std::string& key) {
  return object.contains(key) && object[key].is_string() ? object[key].get<std::string>() : std::string();
}

Eigen::VectorXd angles(const std::filesystem::path& file, const json& object, const std::string& field, int dof) {
  if (!object.is_object() || !object.contains("q") || !object["q"].is_array()) {
    throw InputError(file, 0, field + ".q", "expected an array of joint angles in radians");
  }
  const json& q = object["q"];
  if (static_cast<int>(q.size()) != dof) {
    throw InputError(file, 0, field + ".q",
                     "expected " + std::to_string(dof) + " angles (the robot's joints), got " + std::to_string(q.size()));
  }
  Eigen::VectorXd out(dof);
  for (int i = 0; i < dof; ++i) out[i] = number(file, q[static_cast<std::size_t>(i)], field + ".q[" + std::to_string(i) + "]");
  return out;
}

}  // namespace

SolutionsFile read_solutions_file(const std::filesystem::path& file, int dof) {
  const json doc = read_document(file, "rrsim-solutions/1");
  SolutionsFile out;
  out.scene = optional_string(doc, "scene");
  out.failure = optional_string(doc, "failure");
  if (!doc.contains("solutions") || !doc["solutions"].is_array()) {
    throw InputError(file, 0, "solutions", "expected an array of solutions");
  }
  for (std::size_t k = 0; k < doc["solutions"].size(); ++k) {
    const json& s = doc["solutions"][k];
    const std::string field = "solutions[" + std::to_string(k) + "]";
    SolutionRecord record;
    record.q = angles(file, s, field, dof);
    record.position_error = optional_number(file, s, "position_error", field);
    record.orientation_error = optional_number(file, s, "orientation_error", field);
    record.min_clearance = optional_number(file, s, "min_clearance", field);
    if (const auto it = optional_number(file, s, "iterations", field)) record.iterations = static_cast<int>(*it);
    record.branch = optional_string(s, "branch");
    out.solutions.push_back(std::move(record));
  }
  if (doc.contains("stats") && doc["stats"].is_object()) {
    const json& stats = doc["stats"];
    out.method = optional_string(stats, "method");
    out.solve_us = optional_number(file, stats, "solve_us", "stats");
    if (const auto it = optional_number(file, stats, "iterations", "stats")) out.iterations = static_cast<int>(*it);
  }
  return out;
}

PathFile read_path_file(const std::filesystem::path& file, int dof) {
  const json doc = read_document(file, "rrsim-path/1");
  PathFile out;
  out.scene = optional_string(doc, "scene");
  out.method = optional_string(doc, "method");
  out.min_clearance = optional_number(file, doc, "min_clearance", "path");
  if (!doc.contains("waypoints") || !doc["waypoints"].is_array() || doc["waypoints"].empty()) {
    throw InputError(file, 0, "waypoints", "expected a non-empty array of {t, q}");
  }
  for (std::size_t k = 0; k < doc["waypoints"].size(); ++k) {
    const json& w = doc["waypoints"][k];
    const std::string field = "waypoints[" + std::to_string(k) + "]";
    out.q.push_back(angles(file, w, field, dof));
    if (!w.contains("t")) throw InputError(file, 0, field + ".t", "expected the time in seconds");
    const double t = number(file, w["t"], field + ".t");
    if (!out.t.empty() && t < out.t.back()) {
      throw InputError(file, 0, field + ".t", "times must not decrease (" + std::to_string(t) + " after " +
                                                  std::to_string(out.t.back()) + ")");
    }
    out.t.push_back(t);
  }
  if (doc.contains("events")) {
    if (!doc["events"].is_array()) throw InputError(file, 0, "events", "expected an array of {index, text}");
    for (std::size_t k = 0; k < doc["events"].size(); ++k) {
      const json& e = doc["events"][k];
      const std::string field = "events[" + std::to_string(k) + "]";
      if (!e.is_object() || !e.contains("index") || !e["index"].is_number_integer() || e["index"].get<long long>() < 0 ||
          e["index"].get<long long>() >= static_cast<long long>(out.q.size())) {
        throw InputError(file, 0, field + ".index",
                         "expected a waypoint index 0.." + std::to_string(out.q.size() - 1) +
                             (e.is_object() && e.contains("index") ? ", got " + e["index"].dump() : std::string()));
      }
      if (!e.contains("text") || !e["text"].is_string()) throw InputError(file, 0, field + ".text", "expected a string");
      out.events.push_back({e["index"].get<std::size_t>(), e["text"].get<std::string>()});
    }
  }
  return out;
}

}  // namespace rrsim
