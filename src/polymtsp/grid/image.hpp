#pragma once
// A map image as map_server reads it: rows top to bottom, samples as stored (8 or 16 bit).
#include <cstdint>
#include <string>
#include <vector>

namespace polymtsp::grid {

struct Image {
  int width = 0, height = 0;
  int channels = 1;                    ///< 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int maxval = 255;                    ///< largest sample value (PGM maxval; PNG 2^depth - 1)
  std::vector<std::uint16_t> samples;  ///< width x height x channels, row 0 = top of the picture
  bool has_alpha() const { return channels == 2 || channels == 4; }
  std::uint16_t at(int col, int row, int ch) const { return samples[(static_cast<size_t>(row) * width + col) * channels + ch]; }
};

/// Largest accepted image: width and height up to 2^20 pixels, at most 2^28 pixels in all
/// (a 16384 x 16384 map; 0.05 m pixels cover 800 m x 800 m).
inline constexpr int kMaxImageSide = 1 << 20;
inline constexpr long long kMaxImagePixels = 1LL << 28;

/// Reads a PGM (P5 binary or P2 plain; 8 or 16 bit, maxval 1..65535) or PNG (grey, grey + alpha,
/// RGB, RGBA, palette; 1..16 bit; palettes and transparency chunks expanded as libpng does) from
/// `path`, chosen by the file's first bytes. Throws InputError naming the file for a missing or
/// unreadable file, another type (JPEG, PPM, ...), a malformed or truncated file, or a size
/// beyond the limits above.
Image read_image(const std::string& path);

/// The bytes of an image file (read_image's first step), with its messages for a missing,
/// unreadable or directory path.
std::string read_image_bytes(const std::string& path);

/// Same, from bytes in memory; `source` names them in messages.
Image decode_image(const std::string& bytes, const std::string& source);

/// The two decoders (decode_image picks one).
Image decode_pgm(const std::string& bytes, const std::string& source);
Image decode_png(const std::string& bytes, const std::string& source);

}  // namespace polymtsp::grid
