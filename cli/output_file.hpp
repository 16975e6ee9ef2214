#pragma once
/// @file
/// Output files of the commands: the folder is created, the file written atomically.

#include <filesystem>
#include <string>

namespace rrsim::cli {

/// Writes `text` to `file`, creating its folder first (a user naming out/paper14.json means the
/// folder too). Throws std::runtime_error naming the file when it cannot be written.
void write_output(const std::string& file, const std::string& text);

/// Creates the picture folder `dir` (given by the option `option`) and returns it. Throws
/// InputError naming the folder and the option when it cannot be made.
std::filesystem::path prepare_output_folder(const std::filesystem::path& dir, const std::string& option);

}  // namespace rrsim::cli
