#include "output_file.hpp"

#include "rrsim/export/atomic_file.hpp"
#include "rrsim/import/input_error.hpp"

#include <filesystem>

namespace rrsim::cli {

void write_output(const std::string& file, const std::string& text) {
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  std::error_code ignored;  // a folder that cannot be made shows as the write's own error
  if (!folder.empty()) std::filesystem::create_directories(folder, ignored);
  write_file_atomically(file, text);
}

std::filesystem::path prepare_output_folder(const std::filesystem::path& dir, const std::string& option) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw InputError(dir, 0, option, "cannot create the output folder: " + error.message());
  }
  return dir;
}

}  // namespace rrsim::cli
