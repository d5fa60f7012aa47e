#include "polymtsp/grid/map_yaml.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp::grid {

bool looks_like_map_yaml(const std::string& text) {
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line(text.data() + pos, end - pos);
    if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.remove_prefix(3);  // UTF-8 byte order mark
    if (line.rfind("image", 0) == 0) {
      const size_t colon = line.find_first_not_of(" \t", 5);
      if (colon != std::string_view::npos && line[colon] == ':') return true;
    }
    pos = end + 1;
  }
  return false;
}

namespace {

// yaml-cpp's marks are 0-based; messages count lines from 1 like every other reader.
class Fields {
 public:
  Fields(const YAML::Node& doc, const std::string& source) : doc_(doc), source_(source) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const YAML::Mark m = at.Mark();
    if (m.is_null()) throw InputError(fmt::format("{}: {}", source_, what));
    throw InputError(fmt::format("{}:{}: {}", source_, m.line + 1, what));
  }

  YAML::Node required(const std::string& key) const {
    const YAML::Node n = doc_[key];
    if (!n)
      throw InputError(
          fmt::format("{}: no '{}' key (a map_server map YAML needs image, resolution, origin, negate, "
                      "occupied_thresh and free_thresh)",
                      source_, key));
    return n;
  }

  double number(const YAML::Node& n, const std::string& key) const {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, fmt::format("{} must be a finite number, got '{}'", key, n.IsScalar() ? n.Scalar() : "a list or map"));
    return v;
  }

  double threshold(const std::string& key) const {
    const YAML::Node n = required(key);
    const double v = number(n, key);
    if (v < 0 || v > 1) fail(n, fmt::format("{} must be in [0, 1], got {}", key, v));
    return v;
  }

  const YAML::Node& doc() const { return doc_; }
  const std::string& source() const { return source_; }

 private:
  YAML::Node doc_;
  const std::string& source_;
};

std::string resolve_image(const std::string& image, const std::string& source) {
  namespace fs = std::filesystem;
  const fs::path p(image);
  if (p.is_absolute()) return image;
  const fs::path dir = fs::path(source).parent_path();
  return dir.empty() ? image : (dir / p).string();
}

MapMode parse_mode(const Fields& f) {
  const YAML::Node n = f.doc()["mode"];
  if (!n) return MapMode::Trinary;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "trinary") return MapMode::Trinary;
  if (s == "scale") return MapMode::Scale;
  if (s == "raw") return MapMode::Raw;
  f.fail(n, fmt::format("mode must be trinary, scale or raw, got '{}'", n.IsScalar() ? s : "a list or map"));
}

// map_server reads negate as an integer, else as a boolean; 0/1 and true/false here.
bool parse_negate(const Fields& f) {
  const YAML::Node n = f.required("negate");
  int i = 0;
  bool b = false;
  if (n.IsScalar() && YAML::convert<int>::decode(n, i) && (i == 0 || i == 1)) return i == 1;
  if (n.IsScalar() && YAML::convert<bool>::decode(n, b)) return b;
  f.fail(n, fmt::format("negate must be 0, 1, true or false, got '{}'", n.IsScalar() ? n.Scalar() : "a list or map"));
}

void parse_origin(const Fields& f, MapYaml& y) {
  const YAML::Node n = f.required("origin");
  if (!n.IsSequence() || n.size() != 3) f.fail(n, "origin must be a list [x, y, yaw] (metres, metres, radians)");
  y.origin_x = f.number(n[0], "origin x");
  y.origin_y = f.number(n[1], "origin y");
  y.origin_yaw = f.number(n[2], "origin yaw");
}

// Keys map_server does not read are said (warnings); yaml-cpp keeps the first of two equal
// keys, so a second one would be silently ignored: refused.
void check_keys(const Fields& f, MapYaml& y) {
  static const std::set<std::string> known = {"image",           "resolution",  "origin", "negate",
                                              "occupied_thresh", "free_thresh", "mode"};
  std::set<std::string> seen;
  for (const auto& kv : f.doc()) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (!seen.insert(key).second) f.fail(kv.first, fmt::format("key '{}' given twice", key));
    if (!known.count(key)) y.warnings.push_back(fmt::format("{}: key '{}' is not a map_server key; ignored", f.source(), key));
  }
}

MapYaml parse_fields(const Fields& f) {
  MapYaml y;
  y.source = f.source();
  check_keys(f, y);
  const YAML::Node image = f.required("image");
  if (!image.IsScalar() || image.Scalar().empty()) f.fail(image, "image must be a file name");
  y.image = image.Scalar();
  y.image_path = resolve_image(y.image, f.source());
  const YAML::Node res = f.required("resolution");
  y.resolution = f.number(res, "resolution");
  // Nanometre to kilometre pixels: beyond, the map's coordinates underflow (1e-300 gave "border has
  // zero area") or pass the coordinate limit.
  constexpr double kMinResolution = 1e-9, kMaxResolution = 1e6;
  if (!(y.resolution >= kMinResolution && y.resolution <= kMaxResolution))
    f.fail(res, fmt::format("resolution must be in [{:g}, {:g}] (metres per pixel), got {}", kMinResolution, kMaxResolution,
                            y.resolution));
  parse_origin(f, y);
  y.negate = parse_negate(f);
  y.occupied_thresh = f.threshold("occupied_thresh");
  y.free_thresh = f.threshold("free_thresh");
  if (y.free_thresh >= y.occupied_thresh)
    f.fail(f.doc()["free_thresh"],
           fmt::format("free_thresh ({}) must be below occupied_thresh ({})", y.free_thresh, y.occupied_thresh));
  y.mode = parse_mode(f);
  return y;
}

}  // namespace

MapYaml parse_map_yaml(const std::string& text, const std::string& source) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: malformed YAML: {}", source, e.mark.line + 1, e.msg));
  }
  if (!doc.IsMap()) throw InputError(fmt::format("{}: not a map_server map YAML (expected key: value lines)", source));
  try {
    return parse_fields(Fields(doc, source));
  } catch (const YAML::Exception& e) {  // e.g. a duplicate or odd key yaml-cpp only notices on access
    throw InputError(fmt::format("{}:{}: bad YAML: {}", source, e.mark.line + 1, e.msg));
  }
}

}  // namespace polymtsp::grid
