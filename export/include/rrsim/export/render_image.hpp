#pragma once
/// @file
/// A plain RGB raster, the value the renderers return (OpenCV stays inside export/src),
/// its colours, and PNG output.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rrsim {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// `over` laid on `under` with opacity `alpha` in [0, 1], rounded to the nearest level.
Rgb blend(Rgb under, Rgb over, double alpha);

/// Largest difference of one channel between two colours.
int colour_distance(Rgb a, Rgb b);

/// Row-major RGB pixels, (0, 0) at the top left.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 bytes per pixel

  /// Colour of pixel (x, y); throws std::out_of_range outside the image.
  Rgb at(int x, int y) const;
};

/// PNG bytes of an image. Throws std::runtime_error when encoding fails.
std::string encode_png(const Image& image);

/// Writes the image as PNG, atomically (write_file_atomically).
void write_png(const std::filesystem::path& file, const Image& image);

}  // namespace rrsim
