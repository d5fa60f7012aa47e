// Picks the decoder from the file's magic bytes; map_server (ImageMagick) reads many types,
// polymtsp the two that map_saver and SLAM tools write.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/grid/image.hpp"

namespace polymtsp::grid {

namespace {

std::string read_bytes_of(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(fmt::format("{}: image file not found", path));
  if (fs::is_directory(st)) throw InputError(fmt::format("{}: image is a directory, not a file", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open image file", path));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read image file", path));
  return s.str();
}

std::string kind_of(const std::string& b) {
  auto starts = [&](std::string_view m) { return b.compare(0, m.size(), m) == 0; };
  if (starts("\xFF\xD8\xFF")) return "a JPEG image";
  if (starts("P1") || starts("P4")) return "a PBM bitmap";
  if (starts("P3") || starts("P6")) return "a PPM colour image";
  if (starts("P7")) return "a PAM image";
  if (starts("GIF8")) return "a GIF image";
  if (starts("BM")) return "a BMP image";
  if (starts("II*") || starts(std::string_view("MM\0*", 4))) return "a TIFF image";
  return "not an image polymtsp reads";
}

}  // namespace

Image decode_image(const std::string& bytes, const std::string& source) {
  if (bytes.empty()) throw InputError(fmt::format("{}: image file is empty", source));
  if (bytes.compare(0, 2, "P5") == 0 || bytes.compare(0, 2, "P2") == 0) return decode_pgm(bytes, source);
  if (bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return decode_png(bytes, source);
  throw InputError(fmt::format("{}: unsupported image type ({}; map images must be PGM P5/P2 or PNG)", source, kind_of(bytes)));
}

std::string read_image_bytes(const std::string& path) { return read_bytes_of(path); }

Image read_image(const std::string& path) { return decode_image(read_image_bytes(path), path); }

}  // namespace polymtsp::grid
