#include "rrsim/import/input_error.hpp"

#include <algorithm>

namespace rrsim {
namespace {

// The command prints what() as the one line of its error report, so line breaks become spaces.
std::string one_line(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return text;
}

std::string compose(const std::filesystem::path& file, int line, const std::string& field, const std::string& message) {
  std::string text = file.empty() ? std::string("<input>") : file.string();
  if (line > 0) text.append(":").append(std::to_string(line));
  text.append(": ");
  if (!field.empty()) text.append(field).append(": ");
  return one_line(text.append(message));
}

}  // namespace

InputError::InputError(std::filesystem::path file, int line, std::string field, const std::string& message)
    : std::runtime_error(compose(file, line, field, message)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

}  // namespace rrsim
