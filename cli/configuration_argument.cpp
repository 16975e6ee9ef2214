#include "configuration_argument.hpp"

#include "rrsim/import/input_error.hpp"

#include <charconv>
#include <cmath>
#include <vector>

namespace rrsim::cli {

Eigen::VectorXd parse_degrees(const std::string& text, int dof, const std::string& option) {
  std::vector<double> values;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    std::string token = text.substr(begin, end - begin);
    const auto first = token.find_first_not_of(" \t");
    const auto last = token.find_last_not_of(" \t");
    token = first == std::string::npos ? std::string() : token.substr(first, last - first + 1);
    double value = 0.0;
    const auto [ptr, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || error != std::errc() || ptr != token.data() + token.size() || !std::isfinite(value)) {
      throw InputError("command line", 0, option,
                       "value " + std::to_string(values.size() + 1) + " \"" + token + "\" is not a finite number of degrees");
    }
    values.push_back(value);
    begin = end + 1;
  }
  if (static_cast<int>(values.size()) != dof) {
    throw InputError("command line", 0, option,
                     "expected " + std::to_string(dof) + " joint angles, got " + std::to_string(values.size()));
  }
  Eigen::VectorXd q(dof);
  for (int i = 0; i < dof; ++i) q[i] = values[i] * M_PI / 180.0;
  return q;
}

}  // namespace rrsim::cli
