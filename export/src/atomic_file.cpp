#include "rrsim/export/atomic_file.hpp"

#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>

namespace rrsim {

void write_file_atomically(const std::filesystem::path& file, std::string_view contents) {
  namespace fs = std::filesystem;
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  // A unique name beside the target keeps the rename on one file system, hence atomic.
  std::random_device entropy;
  const fs::path temporary = folder / ("." + file.filename().string() + ".tmp" + std::to_string(entropy()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(file.string() + ": cannot write (folder missing or not writable)");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error(file.string() + ": write failed (disk full?)");
    }
  }
  std::error_code error;
  fs::rename(temporary, file, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error(file.string() + ": cannot replace: " + error.message());
  }
}

}  // namespace rrsim
