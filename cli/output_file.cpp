#include "output_file.hpp"

#include "rrsim/export/atomic_file.hpp"

#include <filesystem>

namespace rrsim::cli {

void write_output(const std::string& file, const std::string& text) {
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  std::error_code ignored;  // a folder that cannot be made shows as the write's own error
  if (!folder.empty()) std::filesystem::create_directories(folder, ignored);
  write_file_atomically(file, text);
}

}  // namespace rrsim::cli
