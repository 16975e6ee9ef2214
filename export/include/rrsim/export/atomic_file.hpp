#pragma once
/// @file
/// Writing output files so that a reader never sees half of one: the text goes to a
/// temporary file beside the target, which is renamed over it only when complete.

#include <filesystem>
#include <string_view>

namespace rrsim {

/// Writes `contents` to `file` atomically. Throws std::runtime_error naming the file.
void write_file_atomically(const std::filesystem::path& file, std::string_view contents);

}  // namespace rrsim
