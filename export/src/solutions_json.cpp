#include "rrsim/export/solutions_json.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace rrsim {

std::string solutions_json(const Scene& scene, const IkResult& result) {
  nlohmann::json solutions = nlohmann::json::array();
  for (const IkSolution& s : result.solutions) {
    nlohmann::json q = nlohmann::json::array(), q_deg = nlohmann::json::array();
    for (int i = 0; i < s.q.size(); ++i) {
      q.push_back(s.q[i]);
      q_deg.push_back(s.q[i] * 180.0 / M_PI);
    }
    nlohmann::json passages = nlohmann::json::array();
    for (const PassageCheck& p : s.report.passages) {
      passages.push_back({{"obstacle", scene.obstacles[p.passage.obstacle].name}, {"link", p.passage.link}});
    }
    nlohmann::json entry = {{"q", q},
                            {"q_deg", q_deg},
                            {"position_error", s.report.position_error},
                            {"orientation_error", s.report.orientation_error},
                            {"min_clearance", std::isfinite(s.report.min_clearance) ? nlohmann::json(s.report.min_clearance)
                                                                                    : nlohmann::json(nullptr)},
                            {"self_clearance", s.report.self_clearance},
                            {"passages", passages},
                            {"branch", s.branch},
                            {"iterations", s.iterations}};
    if (!scene.meshes.empty()) entry["mesh_clearance"] = s.report.mesh_clearance;
    solutions.push_back(entry);
  }
  nlohmann::json doc = {{"format", "rrsim-solutions/1"},
                        {"scene", scene.name},
                        {"solutions", solutions},
                        {"stats",
                         {{"solve_us", result.solve_us},
                          {"iterations", result.iterations},
                          {"candidates", result.candidates},
                          {"method", result.method},
                          {"plan", result.plan}}}};
  if (!result.passages.empty()) doc["stats"]["passages"] = result.passages;
  if (!result.failure.empty()) doc["failure"] = result.failure;
  return doc.dump(2) + "\n";
}

std::string solutions_summary(const Scene& scene, const IkResult& result) {
  std::ostringstream out;
  out.precision(4);
  out << "scene " << scene.name << ": " << result.solutions.size() << " solution"
      << (result.solutions.size() == 1 ? "" : "s") << " (" << result.method << ", " << result.candidates
      << " candidate" << (result.candidates == 1 ? "" : "s") << ", " << result.solve_us << " us)\n";
  if (!result.plan.empty()) out << "  joints: " << result.plan << "\n";
  if (!result.passages.empty()) out << "  passages " << result.passages << "\n";
  for (std::size_t k = 0; k < result.solutions.size(); ++k) {
    const IkSolution& s = result.solutions[k];
    out << "  #" << k + 1 << ": clearance " << s.report.min_clearance << " m";
    if (!scene.meshes.empty()) out << " (to the meshes themselves " << s.report.mesh_clearance << " m)";
    out << ", pose error " << s.report.position_error
        << " m / " << s.report.orientation_error << " rad, " << s.iterations << " iterations, branches " << s.branch
        << "\n";
  }
  if (result.solutions.empty()) out << "  no solution: " << result.failure << "\n";
  return out.str();
}

}  // namespace rrsim
