#pragma once
/// @file
/// The one exception type for unusable input: it names the file, the line (when the
/// parser knows it) and the field, and says what was expected. The command prints
/// what() on one line and exits with status 2.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace rrsim {

class InputError : public std::runtime_error {
 public:
  /// `line` is 1-based, 0 when unknown; `field` is a dotted path such as "obstacles[2].radius".
  InputError(std::filesystem::path file, int line, std::string field, const std::string& message);

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::filesystem::path file_;
  int line_;
  std::string field_;
};

}  // namespace rrsim
