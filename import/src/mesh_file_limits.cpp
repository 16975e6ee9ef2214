#include "mesh_file_limits.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string_view>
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

// A token of the file quoted in a message: control bytes written as \xNN, long ones cut.
std::string shown(std::string_view token) {
  std::string out = "'";
  for (const char c : token.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out + (token.size() > 40 ? "...'" : "'");
}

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

// One property of a PLY element: a scalar of `bytes`, or a list whose length is of `bytes` and
// whose entries are of `entry_bytes`.
struct PlyProperty {
  std::string type;  // the scalar's, or the list length's
  std::uintmax_t bytes = 0;
  bool list = false;
  std::uintmax_t entry_bytes = 0;
};

struct PlyElement {
  std::string name;
  std::uintmax_t count = 0;
  std::vector<PlyProperty> layout;
};

// The binary bytes of one entry of `e` at least: its scalars and its lists' lengths.
std::uintmax_t least_binary_bytes(const PlyElement& e) {
  std::uintmax_t bytes = 0;
  for (const PlyProperty& p : e.layout) bytes += p.bytes;
  return bytes;
}

// The largest value a PLY integer type holds (a list's length must be one).
std::uintmax_t largest_of(const std::string& type) {
  if (type == "char" || type == "int8") return 127;
  if (type == "uchar" || type == "uint8") return 255;
  if (type == "short" || type == "int16") return 32767;
  if (type == "ushort" || type == "uint16") return 65535;
  if (type == "int" || type == "int32") return 2147483647;
  return 4294967295;  // uint, and the float types assimp converts
}

// The body of a PLY from byte `body` on (format 0 ASCII, 1 binary little-endian, 2 big-endian),
// walked entry by entry as assimp 5.2 reads it (in ASCII one line per entry, the values it lacks
// left out): assimp reserves each list's length as it reads it, unchecked, so a face whose length
// says billions (a 211-byte ASCII file: "39999999931" for a uchar) exhausts the memory. A length
// beyond its type or beyond what the rest of the file can hold is refused. Where an ASCII body
// has fewer lines than entries, assimp reads its last line again for every entry left, of this
// element and the later ones (a vertex line "39999999931 2 1" becomes a face of that length); so
// that line is checked once for each. Where a binary body ends before its last entry, assimp reads
// on past the end (bytes 0x0a there: a 220-byte file whose second face is missing gave it a uint
// list length of 168430090, and it took 1.4 GB before it refused the file), so such a body is
// refused as truncated.
std::optional<std::string> check_ply_lists(const std::filesystem::path& file, std::size_t body,
                                           const std::vector<PlyElement>& elements, int format) {
  const bool any_list = std::any_of(elements.begin(), elements.end(), [](const PlyElement& e) {
    return std::any_of(e.layout.begin(), e.layout.end(), [](const PlyProperty& p) { return p.list; });
  });
  if (!any_list) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = body;
  std::size_t line_start = body;  // ASCII: where the entry's line starts
  std::size_t line_end = body;    // and ends
  bool started = false;           // ASCII: a line has been taken
  bool repeating = false;         // ASCII: the body has no more lines, and assimp reads its last one again
  // The next whitespace-separated token on the entry's line; empty at its end.
  const auto token = [&]() {
    while (at < line_end && std::isspace(static_cast<unsigned char>(data[at]))) ++at;
    const std::size_t from = at;
    while (at < line_end && !std::isspace(static_cast<unsigned char>(data[at]))) ++at;
    return std::string_view(data).substr(from, at - from);
  };
  // An unsigned binary integer of `bytes` at `at`; false past the end.
  const auto binary_length = [&](std::uintmax_t bytes, std::uintmax_t& value) {
    if (at + bytes > data.size()) return false;
    value = 0;
    for (std::uintmax_t k = 0; k < bytes; ++k) {
      const std::uintmax_t byte = static_cast<unsigned char>(data[at + (format == 2 ? k : bytes - 1 - k)]);
      value = (value << 8) | byte;
    }
    at += bytes;
    return true;
  };
  for (const PlyElement& e : elements) {
    for (std::uintmax_t entry = 0; entry < e.count; ++entry) {
      const auto truncated = [&]() {
        return "PLY " + e.name + " " + std::to_string(entry) + ": the binary body ends inside it (of " +
               std::to_string(e.count) + " declared; truncated)";
      };
      if (format == 0) {
        const std::size_t next = started ? line_end + 1 : body;
        if (next >= data.size()) {
          if (!started) return std::nullopt;
          repeating = true;
        } else {
          line_start = next;
          line_end = std::min(data.find('\n', next), data.size());
        }
        at = line_start;
        started = true;
      }
      for (const PlyProperty& p : e.layout) {
        if (!p.list) {
          if (format != 0) {
            if ((at += p.bytes) > data.size()) return truncated();
          } else if (token().empty()) {
            break;
          }
          continue;
        }
        std::uintmax_t length = 0;
        const std::uintmax_t left = data.size() - std::min(at, data.size());
        if (format == 0) {
          const std::string_view word = token();
          if (word.empty()) break;
          if (word.size() > 19 || word.find_first_not_of("0123456789") != std::string_view::npos)
            return "PLY " + e.name + " " + std::to_string(entry) + ": list length " + shown(word) +
                   " is not a whole number";
          length = std::stoull(std::string(word));
        } else if (!binary_length(p.bytes, length)) {
          return truncated();
        }
        if (length > largest_of(p.type))
          return "PLY " + e.name + " " + std::to_string(entry) + ": list length " + std::to_string(length) +
                 " does not fit its type " + p.type;
        // ASCII entries need a digit and a separator each; binary ones their bytes.
        const std::uintmax_t need = mul_sat(length, format == 0 ? 2 : p.entry_bytes);
        if (need > left + 1)
          return "PLY " + e.name + " " + std::to_string(entry) + ": list of " + std::to_string(length) +
                 " entries, more than the " + std::to_string(left) + " bytes left in the file hold";
        if (format != 0) {
          if ((at += length * p.entry_bytes) > data.size()) return truncated();
        } else {
          std::uintmax_t read = 0;
          while (read < length && !token().empty()) ++read;
        }
      }
      if (repeating) break;  // every later entry reads that same line: checked once
    }
  }
  return std::nullopt;
}

// PLY: "element NAME COUNT" lines with their properties, up to "end_header".
std::optional<std::string> check_ply(const std::filesystem::path& file, std::uintmax_t size, std::size_t max_triangles) {
  const std::string head = read_prefix(file, 1 << 20);
  if (head.compare(0, 3, "ply") != 0) return std::nullopt;  // assimp says what is wrong
  // assimp 5.2.5 loops for ever over a header that does not end: "end_header" alone on a line.
  std::size_t end = std::string::npos;
  for (std::size_t at = head.find("end_header"); at != std::string::npos; at = head.find("end_header", at + 1)) {
    const std::size_t after = at + 10;
    if (at > 0 && head[at - 1] == '\n' && (after == head.size() || head[after] == '\n' || head[after] == '\r')) {
      end = at;
      break;
    }
  }
  if (end == std::string::npos) return "PLY header without an end_header line in its first MiB (truncated or not a PLY)";
  // assimp ends a header line at CR, NUL and form feed as well as at LF ("property float y\rproperty
  // float z" declares two properties to it), so the lines are split where it splits them.
  std::string header = head.substr(0, end);
  std::replace_if(header.begin(), header.end(), [](char c) { return c == '\r' || c == '\0' || c == '\f'; }, '\n');
  std::istringstream lines(header);
  std::string line;
  bool binary = false;
  std::vector<PlyElement> elements;
  // Bytes of each PLY scalar type; a header naming anything else sends assimp into a loop.
  const std::map<std::string, std::uintmax_t> type_size{
      {"char", 1},  {"uchar", 1},  {"int8", 1},  {"uint8", 1},  {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},   {"uint", 4},   {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  std::getline(lines, line);  // "ply"
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    // A line of any other kind is refused: assimp reads such lines its own way ("pproperty list
    // ..." still declared a list to it), and the walk of the body below must see the entries as
    // assimp does.
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key != "format" && key != "element" && key != "property")
      return "PLY header line " + shown(line) + " is not a comment, obj_info, format, element or property line";
    if (key == "format") {
      std::string kind;
      words >> kind;
      binary = kind.rfind("binary", 0) == 0;
    } else if (key == "element") {
      PlyElement e;
      std::string count;
      words >> e.name >> count;
      // assimp 5.2 reads the count of an element it does not know by name (not vertex, face,
      // tristrips, edge, material) from the start of its name: digits there become its count,
      // unchecked, and it reserves that many entries.
      if (!e.name.empty() && std::isdigit(static_cast<unsigned char>(e.name[0])))
        return "PLY element name " + shown(e.name) + " starts with a digit (assimp would read it as the count)";
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 19)
        return "PLY element " + shown(e.name) + " has an unusable count " + shown(count);
      e.count = std::stoull(count);
      // assimp 5.2 sizes an element's buffer by its first declaration and writes a later one of
      // the same name into it, past its end when that one is longer.
      for (const PlyElement& earlier : elements) {
        if (earlier.name == e.name) return "PLY element " + shown(e.name) + " is declared twice";
      }
      elements.push_back(e);
    } else if (key == "property" && !elements.empty()) {
      std::string type, entry;
      words >> type;
      PlyProperty property;
      // A list stores its length first, then at least one entry for faces; count only the length.
      if (type == "list") {
        words >> type >> entry;
        if (type_size.count(entry) == 0) return "PLY property type " + shown(entry) + " unknown";
        property.list = true;
        property.entry_bytes = type_size.at(entry);
      }
      if (type_size.count(type) == 0) return "PLY property type " + shown(type) + " unknown";
      property.type = type;
      property.bytes = type_size.at(type);
      elements.back().layout.push_back(property);
    }
  }
  std::uintmax_t needed = 0;
  for (const PlyElement& e : elements) {
    if ((e.name == "face" || e.name == "tristrips") && e.count > max_triangles)
      return "PLY declares " + std::to_string(e.count) + " faces, more than the cap of " + std::to_string(max_triangles);
    if (e.name == "vertex" && e.count > mul_sat(3, max_triangles))
      return "PLY declares " + std::to_string(e.count) + " vertices, more than 3 per triangle of the cap of " +
             std::to_string(max_triangles);
    // ASCII entries need at least a digit and a separator per property.
    const std::uintmax_t entry = binary ? least_binary_bytes(e) : 2 * e.layout.size();
    needed = add_sat(needed, mul_sat(e.count, entry));
  }
  if (needed > size)
    return "PLY header declares data of at least " + std::to_string(needed) + " bytes but the file has " +
           std::to_string(size) + " bytes (truncated)";
  // The body starts where assimp starts it: after end_header, an optional CR and every LF (so
  // binary data that begins with the byte 0x0a is read one byte on, and walked so here).
  std::size_t body = end + 10;
  if (body < head.size() && head[body] == '\r') ++body;
  while (body < head.size() && head[body] == '\n') ++body;
  return check_ply_lists(file, body, elements, binary ? (head.find("binary_big_endian") < end ? 2 : 1) : 0);
}

// OFF: a keyword ("OFF", with the optional prefixes ST, C, N, 4 and n: "COFF", "nOFF", ...), then
// "vertices faces edges", the vertex lines and the face lines "n i1 .. in". assimp reads the
// counts as the words that follow the keyword, wherever the lines break (a dimension first after
// the prefix n), or from the first word when there is no keyword. It reserves what they say, so
// they are checked first, and a face of more corners than the file has vertices is refused
// (assimp reads on for ever).
std::optional<std::string> check_off(const std::filesystem::path& file, std::uintmax_t size, std::size_t max_triangles) {
  std::istringstream text(read_prefix(file, static_cast<std::size_t>(size)));
  std::string line;
  auto next_line = [&](std::string& out) {
    while (std::getline(text, out)) {
      const auto first = out.find_first_not_of(" \t\r");
      if (first != std::string::npos && out[first] != '#') return true;
    }
    return false;
  };
  // assimp reads the leading digits of a number and ignores what follows them.
  auto leading = [](const std::string& word) -> std::optional<std::uintmax_t> {
    const std::string digits = word.substr(0, word.find_first_not_of("0123456789"));
    if (digits.empty()) return std::nullopt;
    if (digits.size() > 19) return UINTMAX_MAX;
    return std::stoull(digits);
  };
  std::vector<std::string> counts;  // the keyword's remainder and the words after it
  bool keyword_read = false;
  std::size_t skip = 0;  // the dimension after the prefix n
  while (counts.size() < skip + 2 && next_line(line)) {
    std::istringstream words(line);
    for (std::string w; counts.size() < skip + 2 && words >> w;) {
      if (!keyword_read) {
        keyword_read = true;
        std::size_t at = w.compare(0, 2, "ST") == 0 ? 2 : 0;
        for (const char prefix : {'C', 'N', '4'}) at += at < w.size() && w[at] == prefix ? 1 : 0;
        const bool dimension = at < w.size() && w[at] == 'n';
        if (w.compare(at + (dimension ? 1 : 0), 3, "OFF") == 0) {
          skip = dimension ? 1 : 0;
          w.erase(0, at + (dimension ? 1 : 0) + 3);
          if (w.empty()) continue;
        }
      }
      counts.push_back(w);
    }
  }
  counts.erase(counts.begin(), counts.begin() + static_cast<std::ptrdiff_t>(std::min(skip, counts.size())));
  if (counts.size() < 2) return std::nullopt;
  const auto vertices = leading(counts[0]), faces = leading(counts[1]);
  if (!vertices || !faces) return std::nullopt;  // assimp says what is wrong
  if (*faces > max_triangles)
    return "OFF declares " + std::to_string(*faces) + " faces, more than the cap of " + std::to_string(max_triangles);
  // "x y z\n" and "3 a b c\n" take at least 6 and 8 bytes.
  const std::uintmax_t needed = add_sat(mul_sat(*vertices, 6), mul_sat(*faces, 8));
  if (needed > size)
    return "OFF declares " + std::to_string(*vertices) + " vertices and " + std::to_string(*faces) +
           " faces, more than its " + std::to_string(size) + " bytes can hold (truncated)";
  for (std::uintmax_t v = 0; v < *vertices && next_line(line);) ++v;
  for (std::uintmax_t f = 0; f < *faces && next_line(line); ++f) {
    std::istringstream words(line);
    std::string w;
    words >> w;
    const auto corners = leading(w);
    if (corners && *corners > std::max<std::uintmax_t>(*vertices, 3))
      return "OFF face " + std::to_string(f) + " has " + std::to_string(*corners) + " corners, more than the " +
             std::to_string(*vertices) + " vertices";
  }
  return std::nullopt;
}

// The value of attribute `name` in the start tag `tag` ("" when absent).
std::string attribute(std::string_view tag, std::string_view name) {
  for (std::size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1)) {
    if (at == 0 || !std::isspace(static_cast<unsigned char>(tag[at - 1]))) continue;
    std::size_t k = at + name.size();
    while (k < tag.size() && std::isspace(static_cast<unsigned char>(tag[k]))) ++k;
    if (k >= tag.size() || tag[k] != '=') continue;
    ++k;
    while (k < tag.size() && std::isspace(static_cast<unsigned char>(tag[k]))) ++k;
    if (k >= tag.size() || (tag[k] != '"' && tag[k] != '\'')) continue;
    const std::size_t close = tag.find(tag[k], k + 1);
    if (close == std::string_view::npos) return {};
    return std::string(tag.substr(k + 1, close - k - 1));
  }
  return {};
}

// The text of every <name>...</name> inside `body`, joined by spaces.
std::string contents(std::string_view body, const std::string& name) {
  std::string out;
  const std::string open = "<" + name + ">", close = "</" + name + ">";
  for (std::size_t at = body.find(open); at != std::string_view::npos; at = body.find(open, at + 1)) {
    const std::size_t end = body.find(close, at);
    if (end == std::string_view::npos) break;
    out.append(body.substr(at + open.size(), end - at - open.size())).push_back(' ');
  }
  return out;
}

// Whitespace-separated unsigned integers; nothing when a token is not one.
std::optional<std::vector<std::uintmax_t>> indices(const std::string& text) {
  std::vector<std::uintmax_t> out;
  std::istringstream words(text);
  std::string w;
  while (words >> w) {
    if (w.size() > 19 || w.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    out.push_back(std::stoull(w));
  }
  return out;
}

// Collada primitives whose <p> holds fewer indices than their count asks for, or anything but
// indices, send assimp 5.2.5 into a loop that allocates without end: refuse them first.
std::optional<std::string> check_collada(const std::filesystem::path& file, std::uintmax_t size) {
  const std::string text = read_prefix(file, static_cast<std::size_t>(size));
  // A <float_array> without a usable count, or with fewer values, makes assimp read past them.
  for (std::size_t at = text.find("<float_array"); at != std::string::npos; at = text.find("<float_array", at + 1)) {
    const std::size_t tag_end = text.find('>', at);
    if (tag_end == std::string::npos) return "Collada <float_array> without the end of its tag";
    const std::string_view tag(text.data() + at, tag_end - at);
    const std::string count_text = attribute(tag, "count");
    const auto count = indices(count_text);
    if (!count || count->size() != 1) return "Collada <float_array> has an unusable count " + shown(count_text);
    if (text[tag_end - 1] == '/') continue;
    const std::size_t end = text.find("</float_array>", tag_end);
    if (end == std::string::npos) return "Collada <float_array> without its closing tag";
    std::istringstream values(text.substr(tag_end + 1, end - tag_end - 1));
    std::uintmax_t n = 0;
    for (std::string w; n < count->front() && values >> w;) ++n;
    if (n < count->front())
      return "Collada <float_array count=" + count_text + "> holds only " + std::to_string(n) + " values";
  }
  for (const std::string kind : {"triangles", "polylist"}) {
    const std::string open = "<" + kind, close = "</" + kind + ">";
    for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
      const char next = at + open.size() < text.size() ? text[at + open.size()] : '\0';
      if (!std::isspace(static_cast<unsigned char>(next)) && next != '>') continue;
      const std::size_t tag_end = text.find('>', at);
      if (tag_end == std::string::npos) break;
      if (text[tag_end - 1] == '/') continue;  // empty element
      const std::size_t end = text.find(close, tag_end);
      if (end == std::string::npos) return "Collada <" + kind + "> without its closing tag";
      const std::string_view tag(text.data() + at, tag_end - at);
      const std::string_view body(text.data() + tag_end + 1, end - tag_end - 1);
      const std::string count_text = attribute(tag, "count");
      const auto count = indices(count_text);
      if (!count || count->size() != 1) return "Collada <" + kind + "> has an unusable count " + shown(count_text);
      std::uintmax_t stride = 0;
      for (std::size_t in = body.find("<input"); in != std::string_view::npos; in = body.find("<input", in + 1)) {
        const auto offset = indices(attribute(body.substr(in, body.find('>', in) - in), "offset"));
        if (offset && offset->size() == 1) stride = std::max(stride, offset->front() + 1);
      }
      stride = std::max<std::uintmax_t>(stride, 1);
      std::uintmax_t corners = 3 * count->front();
      if (kind == "polylist") {
        const auto vcount = indices(contents(body, "vcount"));
        if (!vcount) return "Collada <polylist> has a <vcount> entry that is not a count";
        corners = 0;
        for (std::uintmax_t v : *vcount) corners = add_sat(corners, v);
      }
      const auto p = indices(contents(body, "p"));
      if (!p) return "Collada <" + kind + "> has a <p> entry that is not an index";
      const std::uintmax_t needed = mul_sat(corners, stride);
      if (p->size() < needed)
        return "Collada <" + kind + " count=" + count_text + "> needs " + std::to_string(needed) +
               " indices, its <p> has " + std::to_string(p->size());
    }
  }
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
  // assimp picks its reader by the file's extension; only under a name no reader claims alone does
  // it look at the content, where it recognises PLY and Collada.
  const std::string ext = lower_extension(file);
  if (ext == ".stl") return check_stl(file, file_size, max_triangles);
  if (ext == ".ply") return check_ply(file, file_size, max_triangles);
  if (ext == ".off") return check_off(file, file_size, max_triangles);
  if (ext == ".dae") return check_collada(file, file_size);
  const std::string head = read_prefix(file, 1024);
  std::string lower_head = head;
  std::transform(lower_head.begin(), lower_head.end(), lower_head.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (head.rfind("ply", 0) == 0) return check_ply(file, file_size, max_triangles);
  if (lower_head.find("<collada") != std::string::npos) return check_collada(file, file_size);
  return std::nullopt;
}

}  // namespace rrsim::mesh_detail
