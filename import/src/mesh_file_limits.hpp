#pragma once
/// @file
/// Checks of a mesh file before assimp reads it, so that a file that would need far more memory
/// than the triangle cap allows is refused without allocating: the file size against a byte
/// budget, and the counts that binary STL, PLY and OFF headers declare against the cap and
/// against the bytes the file actually holds.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace rrsim::mesh_detail {

/// Bytes a file may have for `max_triangles` triangles (generous for text formats).
std::uintmax_t byte_budget(std::size_t max_triangles);

/// Why `file` (of `file_size` bytes) is refused before reading, or nothing when it may be read.
std::optional<std::string> refuse_before_reading(const std::filesystem::path& file, std::uintmax_t file_size,
                                                 std::size_t max_triangles);

}  // namespace rrsim::mesh_detail
