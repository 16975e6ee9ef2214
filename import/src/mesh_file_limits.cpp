#include "mesh_file_limits.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <vector>

namespace rrsim::mesh_detail {
namespace {

constexpr std::uintmax_t kFixedBytes = 64u << 20;    // textures, headers, materials
constexpr std::uintmax_t kBytesPerTriangle = 320;    // an ASCII STL facet with long numbers

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Saturating arithmetic: declared counts may be anything up to 2^64.
std::uintmax_t mul_sat(std::uintmax_t a, std::uintmax_t b) {
  if (a != 0 && b > UINTMAX_MAX / a) return UINTMAX_MAX;
  return a * b;
}
std::uintmax_t add_sat(std::uintmax_t a, std::uintmax_t b) { return b > UINTMAX_MAX - a ? UINTMAX_MAX : a + b; }

std::string read_prefix(const std::filesystem::path& file, std::size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  std::string text(bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  text.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return text;
}

// assimp takes an STL as binary when its size is exactly 84 + 50 n for the n of its header, and
// as ASCII when it starts with "solid"; anything else is a binary file whose header lies.
std::optional<std::string> check_stl(const std::filesystem::path& file, std::uintmax_t size, std::size_t max_triangles) {
  const std::string head = read_prefix(file, 84);
  const auto first = head.find_first_not_of(" \t\r\n");
  const bool says_solid = first != std::string::npos && head.compare(first, 5, "solid") == 0;
  if (head.size() < 84) {
    if (says_solid) return std::nullopt;
    return "binary STL shorter than its 84-byte header (" + std::to_string(size) + " bytes)";
  }
  std::uint32_t count = 0;
  for (int k = 3; k >= 0; --k) count = (count << 8) | static_cast<unsigned char>(head[80 + k]);
  const std::uintmax_t expected = 84 + 50 * static_cast<std::uintmax_t>(count);
  if (expected == size) {
    if (count > max_triangles)
      return "binary STL declares " + std::to_string(count) + " triangles, more than the cap of " +
             std::to_string(max_triangles);
    return std::nullopt;
  }
  if (says_solid) return std::nullopt;  // ASCII
  return "binary STL header declares " + std::to_string(count) + " triangles (" + std::to_string(expected) +
         " bytes) but the file has " + std::to_string(size) + " bytes (truncated or not an STL)";
}

// PLY: "element NAME COUNT" lines with their properties, up to "end_header".
std::optional<std::string> check_ply(const std::filesystem::path& file, std::uintmax_t size, std::size_t max_triangles) {
  const std::string head = read_prefix(file, 64 * 1024);
  const auto end = head.find("end_header");
  if (head.compare(0, 3, "ply") != 0 || end == std::string::npos) return std::nullopt;  // assimp says what is wrong
  std::istringstream lines(head.substr(0, end));
  std::string line;
  bool binary = false;
  struct Element {
    std::string name;
    std::uintmax_t count = 0;
    std::uintmax_t fixed_bytes = 0;  // binary bytes of one entry at least
    std::uintmax_t properties = 0;
  };
  std::vector<Element> elements;
  auto type_size = [](const std::string& type) -> std::uintmax_t {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "double" || type == "float64") return 8;
    return 4;
  };
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string kind;
      words >> kind;
      binary = kind.rfind("binary", 0) == 0;
    } else if (key == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 19)
        return "PLY element '" + e.name + "' has an unusable count '" + count + "'";
      e.count = std::stoull(count);
      elements.push_back(e);
    } else if (key == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      // A list stores its length first, then at least one entry for faces; count only the length.
      if (type == "list") words >> type;
      elements.back().fixed_bytes += type_size(type);
      ++elements.back().properties;
    }
  }
  std::uintmax_t needed = 0;
  for (const Element& e : elements) {
    if ((e.name == "face" || e.name == "tristrips") && e.count > max_triangles)
      return "PLY declares " + std::to_string(e.count) + " faces, more than the cap of " + std::to_string(max_triangles);
    if (e.name == "vertex" && e.count > mul_sat(3, max_triangles))
      return "PLY declares " + std::to_string(e.count) + " vertices, more than 3 per triangle of the cap of " +
             std::to_string(max_triangles);
    // ASCII entries need at least a digit and a separator per property.
    const std::uintmax_t entry = binary ? e.fixed_bytes : 2 * e.properties;
    needed = add_sat(needed, mul_sat(e.count, entry));
  }
  if (needed > size)
    return "PLY header declares data of at least " + std::to_string(needed) + " bytes but the file has " +
           std::to_string(size) + " bytes (truncated)";
  return std::nullopt;
}

// OFF: an optional "OFF" keyword, then "vertices faces edges".
std::optional<std::string> check_off(const std::filesystem::path& file, std::uintmax_t size, std::size_t max_triangles) {
  std::istringstream text(read_prefix(file, 4096));
  std::string word;
  std::vector<std::string> counts;
  while (counts.size() < 2 && text >> word) {
    if (word[0] == '#') {
      std::string rest;
      std::getline(text, rest);
      continue;
    }
    if (word.find("OFF") != std::string::npos) continue;
    counts.push_back(word);
  }
  if (counts.size() < 2) return std::nullopt;
  for (const std::string& c : counts)
    if (c.empty() || c.find_first_not_of("0123456789") != std::string::npos || c.size() > 19)
      return std::nullopt;  // assimp says what is wrong
  const std::uintmax_t vertices = std::stoull(counts[0]);
  const std::uintmax_t faces = std::stoull(counts[1]);
  if (faces > max_triangles)
    return "OFF declares " + std::to_string(faces) + " faces, more than the cap of " + std::to_string(max_triangles);
  // "x y z\n" and "3 a b c\n" take at least 6 and 8 bytes.
  const std::uintmax_t needed = add_sat(mul_sat(vertices, 6), mul_sat(faces, 8));
  if (needed > size)
    return "OFF declares " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
           " faces, more than its " + std::to_string(size) + " bytes can hold (truncated)";
  return std::nullopt;
}

}  // namespace

std::uintmax_t byte_budget(std::size_t max_triangles) {
  return add_sat(kFixedBytes, mul_sat(kBytesPerTriangle, max_triangles));
}

std::optional<std::string> refuse_before_reading(const std::filesystem::path& file, std::uintmax_t file_size,
                                                 std::size_t max_triangles) {
  if (file_size > byte_budget(max_triangles))
    return "file of " + std::to_string(file_size) + " bytes exceeds the budget of " +
           std::to_string(byte_budget(max_triangles)) + " bytes for at most " + std::to_string(max_triangles) +
           " triangles";
  const std::string ext = lower_extension(file);
  if (ext == ".stl") return check_stl(file, file_size, max_triangles);
  if (ext == ".ply") return check_ply(file, file_size, max_triangles);
  if (ext == ".off") return check_off(file, file_size, max_triangles);
  return std::nullopt;
}

}  // namespace rrsim::mesh_detail
