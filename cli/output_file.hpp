#pragma once
/// @file
/// Output files of the commands: the folder is created, the file written atomically.

#include <string>

namespace rrsim::cli {

/// Writes `text` to `file`, creating its folder first (a user naming out/paper14.json means the
/// folder too). Throws std::runtime_error naming the file when it cannot be written.
void write_output(const std::string& file, const std::string& text);

}  // namespace rrsim::cli
