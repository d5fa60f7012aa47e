// PGM (netpbm "portable graymap"): a text header "P5|P2 width height maxval" with '#' comments,
// then the raster, top row first: P5 binary (1 byte a sample, 2 big-endian bytes when maxval >
// 255), P2 decimal numbers. No library in Debian 12 reads it for us (libnetpbm is gone), and
// the format is a few lines.
#include <fmt/format.h>

#include <cctype>
#include <charconv>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/grid/image.hpp"

namespace polymtsp::grid {

namespace {

class PgmScanner {
 public:
  PgmScanner(const std::string& b, const std::string& source) : b_(b), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(fmt::format("{}: PGM {}", source_, what)); }

  // Skips whitespace and '#' comments (allowed anywhere in the header).
  void skip_blanks() {
    while (pos_ < b_.size()) {
      const unsigned char c = static_cast<unsigned char>(b_[pos_]);
      if (c == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n' && b_[pos_] != '\r') ++pos_;
      } else if (std::isspace(c)) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  long long number(const char* what, long long lo, long long hi) {
    skip_blanks();
    long long v = 0;
    const char* first = b_.data() + pos_;
    const char* last = b_.data() + b_.size();
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || end == first || (end < last && !std::isspace(static_cast<unsigned char>(*end)) && *end != '#'))
      fail(pos_ >= b_.size() ? fmt::format("is truncated (no {})", what) : fmt::format("has a bad {}", what));
    if (v < lo || v > hi) fail(fmt::format("{} {} is outside [{}, {}]", what, v, lo, hi));
    pos_ = static_cast<size_t>(end - b_.data());
    return v;
  }

  // The single whitespace character between maxval and a P5 raster.
  void raster_start() {
    if (pos_ >= b_.size() || !std::isspace(static_cast<unsigned char>(b_[pos_]))) fail("is truncated (no raster)");
    ++pos_;
  }

  size_t pos() const { return pos_; }
  void skip_to(size_t at) { pos_ = at; }

  // After the raster only whitespace may follow: more bytes mean a header that states too small
  // a size (the map would be read cropped) or a second image, which map_server ignores.
  void expect_end(const Image& img) {
    const size_t at = pos_;
    while (pos_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[pos_]))) ++pos_;
    if (pos_ < b_.size())
      fail(fmt::format("has {} more bytes after its {} x {} raster (a header with the wrong size, or a second image?)",
                       b_.size() - at, img.width, img.height));
  }

 private:
  const std::string& b_;
  const std::string& source_;
  size_t pos_ = 2;  // after the magic number
};

void read_binary_raster(const std::string& b, size_t at, Image& img, const PgmScanner& s) {
  const size_t n = img.samples.size();
  const size_t bytes = img.maxval > 255 ? 2 : 1;
  if (b.size() - at < n * bytes)
    s.fail(fmt::format("raster is truncated: {} bytes for {} x {} pixels, {} needed", b.size() - at, img.width, img.height,
                       n * bytes));
  const auto* p = reinterpret_cast<const unsigned char*>(b.data() + at);
  for (size_t i = 0; i < n; ++i) {
    const unsigned v = bytes == 2 ? (p[2 * i] << 8 | p[2 * i + 1]) : p[i];
    if (v > static_cast<unsigned>(img.maxval)) s.fail(fmt::format("sample {} exceeds maxval {}", v, img.maxval));
    img.samples[i] = static_cast<std::uint16_t>(v);
  }
}

}  // namespace

Image decode_pgm(const std::string& b, const std::string& source) {
  PgmScanner s(b, source);
  Image img;
  img.width = static_cast<int>(s.number("width", 1, kMaxImageSide));
  img.height = static_cast<int>(s.number("height", 1, kMaxImageSide));
  if (static_cast<long long>(img.width) * img.height > kMaxImagePixels)
    s.fail(fmt::format("is {} x {} pixels, above the limit of {} pixels", img.width, img.height, kMaxImagePixels));
  img.maxval = static_cast<int>(s.number("maxval", 1, 65535));
  img.channels = 1;
  img.samples.assign(static_cast<size_t>(img.width) * img.height, 0);
  if (b[1] == '5') {
    s.raster_start();
    read_binary_raster(b, s.pos(), img, s);
    s.skip_to(s.pos() + img.samples.size() * (img.maxval > 255 ? 2 : 1));
  } else {
    for (auto& v : img.samples) v = static_cast<std::uint16_t>(s.number("sample", 0, img.maxval));
  }
  s.expect_end(img);
  return img;
}

}  // namespace polymtsp::grid
