#include "rrsim/geometry/number_text.hpp"

#include <charconv>
#include <sstream>

namespace rrsim {

std::string format_number(double value, int precision) {
  std::ostringstream out;
  out.precision(precision);
  out << (value == 0.0 ? 0.0 : value);
  return out.str();
}

std::string format_vector(const Eigen::Ref<const Eigen::VectorXd>& v, int precision) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) out += ", ";
    out += format_number(v[i], precision);
  }
  out += ']';
  return out;
}

std::string shortest_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace rrsim
