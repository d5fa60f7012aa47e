#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/geometry/geos_context.hpp"
#include "polymtsp/geometry/local_frame.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/problem/problem_input.hpp"
#include "polymtsp/text/sha256.hpp"

namespace polymtsp::io {

using geometry::Point;
using geometry::Ring;

const char* format_name(FileFormat f) {
  switch (f) {
    case FileFormat::MapPoints:
      return "MAP_POINTS";
    case FileFormat::Simple:
      return "simple";
    case FileFormat::MtspInstance:
      return "mtsp-instance";
    case FileFormat::Tsplib:
      return "TSPLIB";
    case FileFormat::Wkt:
      return "WKT";
    case FileFormat::RosGrid:
      return "map_server";
  }
  return "?";
}

namespace {

// A file of unknown size (pipe, process substitution) read as a stream, stopping one chunk past
// the limit so that an endless source cannot exhaust memory.
std::string read_stream(std::ifstream& in, const std::string& path, size_t max_bytes) {
  std::string s;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    s.append(buf, static_cast<size_t>(in.gcount()));
    if (s.size() > max_bytes) throw InputError(fmt::format("{}: file is more than {} bytes, above the limit", path, max_bytes));
  }
  if (in.bad()) throw InputError(fmt::format("{}: cannot read file", path));
  return s;
}

const char* non_file_kind(std::filesystem::file_type t) {
  switch (t) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return nullptr;
  }
}

}  // namespace

std::string read_text_file(const std::string& path, size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_type type = fs::status(path, ec).type();  // follows symlinks
  // Devices and sockets are no input files (/dev/zero would never end); a directory's "size"
  // from seeking is meaningless. Regular files and pipes are read.
  if (const char* kind = non_file_kind(type)) throw InputError(fmt::format("{}: is {}, not a file", path, kind));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  if (type != fs::file_type::regular) return read_stream(in, path, max_bytes);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot read file", path));
  if (size > max_bytes) throw InputError(fmt::format("{}: file is {} bytes, above the limit of {} bytes", path, size, max_bytes));
  std::string s(static_cast<size_t>(size), '\0');
  in.read(s.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) throw InputError(fmt::format("{}: cannot read file", path));
  return s;
}

namespace {

struct Line {
  int number;        // 1-based
  std::string text;  // trimmed, comment-free
};

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

// Input text quoted in a message, cut so that the message stays one readable line.
std::string excerpt(std::string_view s) {
  constexpr size_t kMax = 60;
  return s.size() <= kMax ? std::string(s) : std::string(s.substr(0, kMax)) + "...";
}

// Editors on Windows prefix UTF-8 files with a byte order mark; it is no content in any format.
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

std::vector<Line> split_lines(const std::string& text, const std::string& source) {
  size_t nonprint = 0;
  for (unsigned char c : text) {
    if (c == 0) throw InputError(fmt::format("{}: binary data (NUL byte), not a text map file", source));
    if (c < 32 && c != '\n' && c != '\r' && c != '\t') ++nonprint;
  }
  if (nonprint > 0)
    throw InputError(fmt::format("{}: binary data ({} control characters), not a text map file", source, nonprint));
  std::vector<Line> out;
  int no = 0;
  size_t pos = std::string_view(text).substr(0, kUtf8Bom.size()) == kUtf8Bom ? kUtf8Bom.size() : 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    ++no;
    std::string_view raw(text.data() + pos, nl - pos);
    const size_t hash = raw.find('#');
    if (hash != std::string_view::npos) raw = raw.substr(0, hash);
    std::string t = trim(raw);
    if (!t.empty()) out.push_back({no, std::move(t)});
    pos = nl + 1;
  }
  return out;
}

std::vector<std::string_view> tokens(const std::string& s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == ',')) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != ',') ++j;
    if (j > i) out.emplace_back(s.data() + i, j - i);
    i = j;
  }
  return out;
}

class Parser {
 public:
  Parser(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", source_, line, what));
  }
  double number(std::string_view tok, int line) const {
    double v = 0;
    const char* b = tok.data();
    const char* e = tok.data() + tok.size();
    if (!tok.empty() && *b == '+') ++b;
    auto [p, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range) fail(line, fmt::format("number '{}' is out of range", excerpt(tok)));
    if (ec != std::errc() || p != e) fail(line, fmt::format("bad number '{}'", excerpt(tok)));
    if (!std::isfinite(v)) fail(line, fmt::format("non-finite number '{}'", excerpt(tok)));
    return v;
  }
  long integer(std::string_view tok, int line) const {
    long v = 0;
    auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec == std::errc::result_out_of_range) fail(line, fmt::format("integer '{}' is out of range", excerpt(tok)));
    if (ec != std::errc() || p != tok.data() + tok.size()) fail(line, fmt::format("bad integer '{}'", excerpt(tok)));
    return v;
  }
  /// The point in columns first and first + 1 of a line that must have exactly first + 2 columns
  /// (a column too many means the file is not laid out as this format says), or at least that
  /// many where the format documents extra columns (Faigl's CITY_POINTS).
  enum class Extra { Refuse, Ignore };
  Point point(const std::vector<std::string_view>& t, size_t first, int line, const char* what,
              Extra extra = Extra::Refuse) const {
    if (t.size() < first + 2 || (extra == Extra::Refuse && t.size() > first + 2))
      fail(line, fmt::format("expected {} numbers for {}, got {}", first + 2, what, t.size()));
    return {number(t[first], line), number(t[first + 1], line)};
  }
  /// "x y" or "id x y" (the id an integer, not used): city lists in the simple format.
  Point city(const std::vector<std::string_view>& t, int line) const {
    if (t.size() == 3) integer(t[0], line);
    return point(t, t.size() == 3 ? 1 : 0, line, "a city");
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

struct Section {
  std::string name;  // upper-case, without brackets
  int line;
  std::vector<Line> body;
};

std::vector<Section> split_sections(const std::vector<Line>& lines, const Parser& P) {
  std::vector<Section> out;
  for (const Line& l : lines) {
    if (l.text.front() == '[') {
      const size_t close = l.text.find(']');
      if (close == std::string::npos) P.fail(l.number, fmt::format("unterminated section header '{}'", excerpt(l.text)));
      const std::string name = upper(trim(std::string_view(l.text).substr(1, close - 1)));
      if (!trim(std::string_view(l.text).substr(close + 1)).empty())
        P.fail(l.number, fmt::format("unexpected text after section header [{}]", name));
      out.push_back({name, l.number, {}});
    } else {
      if (out.empty()) P.fail(l.number, fmt::format("text before the first section: '{}'", excerpt(l.text)));
      out.back().body.push_back(l);
    }
  }
  return out;
}

void require_nonempty(const Section& s, const Parser& P) {
  if (s.body.empty()) P.fail(s.line, fmt::format("empty [{}] section", s.name));
}

MapFile parse_simple(const std::vector<Section>& secs, const Parser& P) {
  MapFile m;
  m.format = FileFormat::Simple;
  bool have_border = false;
  for (const Section& s : secs) {
    if (s.name == "SCALE") {
      require_nonempty(s, P);
      const auto t = tokens(s.body[0].text);
      if (t.size() != 1 || s.body.size() != 1) P.fail(s.body[0].number, "[SCALE] must hold exactly one number");
      m.scale = P.number(t[0], s.body[0].number);
      if (!problem::acceptable_scale(m.scale)) P.fail(s.body[0].number, "scale " + problem::scale_rule(m.scale));
    } else if (s.name == "BORDER" || s.name == "OBSTACLE") {
      require_nonempty(s, P);
      Ring r;
      for (const Line& l : s.body) r.push_back(P.point(tokens(l.text), 0, l.number, "a vertex"));
      if (s.name == "BORDER") {
        if (have_border) P.fail(s.line, "second [BORDER] section");
        have_border = true;
        m.border = std::move(r);
      } else {
        m.holes.push_back(std::move(r));
      }
    } else if (s.name == "CITIES") {
      for (const Line& l : s.body) m.cities.push_back(P.city(tokens(l.text), l.number));
    } else {
      m.warnings.push_back(fmt::format("{}:{}: skipping unknown section [{}]", P.source(), s.line, s.name));
    }
  }
  if (!have_border) throw InputError(fmt::format("{}: no [BORDER] section", P.source()));
  m.has_map = true;
  return m;
}

MapFile parse_map_points(const std::vector<Section>& secs, const Parser& P) {
  MapFile m;
  m.format = FileFormat::MapPoints;
  std::unordered_map<long, Point> pts;
  for (const Section& s : secs) {
    if (s.name != "MAP_POINTS") continue;
    for (const Line& l : s.body) {
      const auto t = tokens(l.text);
      if (t.size() < 3) P.fail(l.number, fmt::format("expected 'id x y' in [MAP_POINTS], got '{}'", excerpt(l.text)));
      const long id = P.integer(t[0], l.number);
      if (!pts.emplace(id, P.point(t, 1, l.number, "a map point", Parser::Extra::Ignore)).second)
        P.fail(l.number, fmt::format("point id {} defined twice", id));
    }
  }
  auto ring_of = [&](const Section& s) {
    require_nonempty(s, P);
    Ring r;
    for (const Line& l : s.body) {
      const auto t = tokens(l.text);
      for (auto tok : t) {
        const long id = P.integer(tok, l.number);
        auto it = pts.find(id);
        if (it == pts.end()) P.fail(l.number, fmt::format("point id {} in [{}] is not defined in [MAP_POINTS]", id, s.name));
        r.push_back(it->second);
      }
    }
    return r;
  };
  bool have_border = false;
  for (const Section& s : secs) {
    if (s.name == "INFO") {
      for (const Line& l : s.body) {
        const size_t eq = l.text.find('=');
        if (eq == std::string::npos) P.fail(l.number, fmt::format("expected KEY=VALUE in [INFO], got '{}'", excerpt(l.text)));
        const std::string key = upper(trim(std::string_view(l.text).substr(0, eq)));
        const std::string val = trim(std::string_view(l.text).substr(eq + 1));
        if (key == "FORMAT" && val != "MAP_POINTS" && val != "MAP_POINTS_CITY_POINTS")
          P.fail(l.number, fmt::format("unsupported FORMAT={} (expected MAP_POINTS or MAP_POINTS_CITY_POINTS)", val));
        if (key == "SCALE") {
          m.scale = P.number(val, l.number);
          if (!problem::acceptable_scale(m.scale)) P.fail(l.number, "scale " + problem::scale_rule(m.scale));
        }
        if (key == "NAME") m.name = val;
        if (key == "UNITS") {
          if (val.empty()) P.fail(l.number, "UNITS must name the world unit (e.g. UNITS=m), got nothing");
          m.world_unit = val;
        }
        if (key == "ROBOT_RADIUS") {
          m.robot_radius = P.number(val, l.number);
          if (m.robot_radius < 0) P.fail(l.number, fmt::format("ROBOT_RADIUS must be >= 0, got {}", m.robot_radius));
        }
      }
    } else if (s.name == "MAP_POINTS") {
      require_nonempty(s, P);
    } else if (s.name == "MAP_BORDER") {
      if (have_border) P.fail(s.line, "second [MAP_BORDER] section");
      have_border = true;
      m.border = ring_of(s);
    } else if (s.name == "MAP_OBSTACLE") {
      m.holes.push_back(ring_of(s));
    } else if (s.name == "CITY_POINTS") {
      for (const Line& l : s.body) {
        const auto t = tokens(l.text);
        if (t.size() < 3) P.fail(l.number, fmt::format("expected 'id x y' in [CITY_POINTS], got '{}'", excerpt(l.text)));
        P.integer(t[0], l.number);
        m.cities.push_back(P.point(t, 1, l.number, "a city", Parser::Extra::Ignore));
      }
    } else if (s.name == "MAP_CONVEX_REGION" || s.name == "MAP_VISIBILITY_GRAPH" || s.name == "CITY_VISIBILITY" ||
               s.name.rfind("MAP_", 0) == 0 || s.name.rfind("CITY_", 0) == 0) {
      // Precomputed structures of Faigl's tools: we compute our own.
    } else {
      m.warnings.push_back(fmt::format("{}:{}: skipping unknown section [{}]", P.source(), s.line, s.name));
    }
  }
  if (!have_border) throw InputError(fmt::format("{}: no [MAP_BORDER] section", P.source()));
  m.has_map = true;
  return m;
}

/// Node lines "id x y" from lines[begin] on, ids numbered 1, 2, ... in order (node 1 is the depot,
/// so a permuted or repeated id would silently change the problem), up to an optional EOF line that
/// ends the file. Shared by mTSP instances and TSPLIB's NODE_COORD_SECTION.
std::vector<Point> read_numbered_nodes(const std::vector<Line>& lines, size_t begin, const Parser& P) {
  std::vector<Point> nodes;
  for (size_t i = begin; i < lines.size(); ++i) {
    const auto t = tokens(lines[i].text);
    if (t.size() == 1 && upper(std::string(t[0])) == "EOF") {
      if (i + 1 < lines.size()) P.fail(lines[i + 1].number, fmt::format("text after EOF: '{}'", excerpt(lines[i + 1].text)));
      break;
    }
    if (t.size() != 3) P.fail(lines[i].number, fmt::format("expected 'id x y', got '{}'", excerpt(lines[i].text)));
    const long id = P.integer(t[0], lines[i].number);
    if (id != static_cast<long>(nodes.size()) + 1)
      P.fail(lines[i].number,
             fmt::format("node id {} where {} was expected (nodes are numbered 1, 2, ... in order)", id, nodes.size() + 1));
    nodes.push_back(P.point(t, 1, lines[i].number, "a node"));
  }
  return nodes;
}

MapFile parse_instance(const std::vector<Line>& lines, const Parser& P) {
  MapFile m;
  m.format = FileFormat::MtspInstance;
  const auto head = tokens(lines[0].text);
  m.name = std::string(head[0]);
  const long sm = P.integer(head[2], lines[0].number);
  constexpr long kMaxSalesmen = std::numeric_limits<int>::max();
  if (sm < 1 || sm > kMaxSalesmen)
    P.fail(lines[0].number, fmt::format("number of salesmen must be between 1 and {}, got {}", kMaxSalesmen, sm));
  m.salesmen = static_cast<int>(sm);
  m.cities = read_numbered_nodes(lines, 1, P);
  return m;
}

// TSPLIB 95 (Reinelt 1995), the specification part: "KEYWORD : value" lines, then data sections.
// Keywords, section names, EOF and enumerated values are matched case-insensitively (as LKH
// reads them); every keyword is checked, none is skipped, and whatever would make the problem
// something else than a symmetric 2-D TSP with coordinate-defined distances is refused.
struct TsplibHeader {
  long dimension = -1;
  int dimension_line = 0;
  std::optional<geometry::Metric> metric;
};

bool is_tsplib_section(const std::string& key) {
  static const char* const kSections[] = {"NODE_COORD_SECTION",  "DEPOT_SECTION",        "DEMAND_SECTION", "EDGE_DATA_SECTION",
                                          "FIXED_EDGES_SECTION", "DISPLAY_DATA_SECTION", "TOUR_SECTION",   "EDGE_WEIGHT_SECTION"};
  return std::find(std::begin(kSections), std::end(kSections), key) != std::end(kSections);
}

geometry::Metric tsplib_metric(const std::string& value, int line, const Parser& P) {
  for (auto m : {geometry::Metric::Euc2d, geometry::Metric::Ceil2d, geometry::Metric::Att})
    if (upper(value) == geometry::metric_name(m)) return m;
  P.fail(line, fmt::format("unsupported EDGE_WEIGHT_TYPE {} (supported: EUC_2D, CEIL_2D, ATT)", excerpt(value)));
}

void tsplib_keyword(const std::string& key, const std::string& value, int line, TsplibHeader& h, MapFile& m, const Parser& P) {
  const std::string v = upper(value);
  if (key == "NAME") {
    m.name = value;
  } else if (key == "COMMENT") {
  } else if (key == "TYPE") {
    if (v != "TSP") P.fail(line, fmt::format("unsupported TYPE {} (only TSP)", excerpt(value)));
  } else if (key == "DIMENSION") {
    h.dimension = P.integer(value, line);
    h.dimension_line = line;
    if (h.dimension < 1) P.fail(line, fmt::format("DIMENSION must be >= 1, got {}", h.dimension));
  } else if (key == "EDGE_WEIGHT_TYPE") {
    h.metric = tsplib_metric(value, line, P);
  } else if (key == "EDGE_WEIGHT_FORMAT") {
    // FUNCTION: weights computed from the coordinates, as EDGE_WEIGHT_TYPE says (e.g. burma14).
    if (v != "FUNCTION") P.fail(line, fmt::format("unsupported EDGE_WEIGHT_FORMAT {} (only FUNCTION)", excerpt(value)));
  } else if (key == "NODE_COORD_TYPE") {
    if (v != "TWOD_COORDS") P.fail(line, fmt::format("unsupported NODE_COORD_TYPE {} (only TWOD_COORDS)", excerpt(value)));
  } else if (key == "DISPLAY_DATA_TYPE") {
    // How a viewer draws the instance; no effect on distances.
    if (v != "COORD_DISPLAY" && v != "NO_DISPLAY" && v != "TWOD_DISPLAY")
      P.fail(line,
             fmt::format("unknown DISPLAY_DATA_TYPE {} (expected COORD_DISPLAY, TWOD_DISPLAY or NO_DISPLAY)", excerpt(value)));
  } else if (key == "CAPACITY" || key == "EDGE_DATA_FORMAT") {
    P.fail(line, fmt::format("unsupported keyword {} (CVRP and graph instances are not supported, only TSP)", excerpt(key)));
  } else {
    P.fail(line, fmt::format("unknown TSPLIB keyword '{}'", excerpt(key)));
  }
}

MapFile parse_tsplib(const std::vector<Line>& lines, const Parser& P) {
  MapFile m;
  m.format = FileFormat::Tsplib;
  TsplibHeader h;
  std::vector<std::string> seen;
  size_t i = 0;
  for (; i < lines.size(); ++i) {
    const Line& l = lines[i];
    const size_t colon = l.text.find(':');
    const std::string key = upper(trim(std::string_view(l.text).substr(0, colon)));
    const std::string value = colon == std::string::npos ? "" : trim(std::string_view(l.text).substr(colon + 1));
    if (is_tsplib_section(key)) {
      if (!value.empty()) P.fail(l.number, fmt::format("unexpected text after {}: '{}'", key, excerpt(value)));
      if (key == "NODE_COORD_SECTION") break;
      P.fail(l.number, fmt::format("unsupported TSPLIB section {} (only NODE_COORD_SECTION)", key));
    }
    if (colon == std::string::npos) P.fail(l.number, fmt::format("expected 'KEYWORD : value', got '{}'", excerpt(l.text)));
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) P.fail(l.number, fmt::format("{} given twice", excerpt(key)));
    seen.push_back(key);
    tsplib_keyword(key, value, l.number, h, m, P);
  }
  if (i == lines.size()) throw InputError(fmt::format("{}: no NODE_COORD_SECTION", P.source()));
  if (h.dimension < 0) P.fail(lines[i].number, "no DIMENSION before NODE_COORD_SECTION");
  if (!h.metric) P.fail(lines[i].number, "no EDGE_WEIGHT_TYPE before NODE_COORD_SECTION");
  m.metric = *h.metric;
  for (size_t k = i + 1; k < lines.size(); ++k) {  // the node list must be the only data section
    const std::string key = upper(trim(std::string_view(lines[k].text).substr(0, lines[k].text.find(':'))));
    if (key == "NODE_COORD_SECTION") P.fail(lines[k].number, "second NODE_COORD_SECTION");
    if (is_tsplib_section(key))
      P.fail(lines[k].number, fmt::format("unsupported TSPLIB section {} (only NODE_COORD_SECTION)", key));
  }
  m.cities = read_numbered_nodes(lines, i + 1, P);
  if (static_cast<size_t>(h.dimension) != m.cities.size())
    P.fail(h.dimension_line, fmt::format("DIMENSION is {} but {} nodes are listed", h.dimension, m.cities.size()));
  return m;
}

// Deeper than any geometry the WKT reader accepts (GEOMETRYCOLLECTION(POLYGON((x y, ...))) is 3),
// far below what GEOS's recursive descent parser survives (it overflowed the stack at about 3e4).
constexpr int kMaxWktNesting = 16;

/// The WKT text of a file: its lines (comments removed) joined by newlines, and where each starts.
struct WktText {
  std::string text;
  std::vector<size_t> starts;  // offset of lines[k] in text
  const std::vector<Line>* lines;
  int line_at(size_t offset) const {
    const auto it = std::upper_bound(starts.begin(), starts.end(), offset);
    return (*lines)[static_cast<size_t>(it - starts.begin()) - 1].number;
  }
};

WktText join_lines(const std::vector<Line>& lines) {
  WktText w;
  w.lines = &lines;
  for (const Line& l : lines) {
    w.starts.push_back(w.text.size());
    w.text += l.text;
    w.text += '\n';
  }
  return w;
}

/// End offset of the one top-level geometry: a tag, then EMPTY or a balanced parenthesised body.
/// Refuses nesting deeper than kMaxWktNesting before GEOS recurses into it. Text that is no such
/// geometry is left to GEOS to refuse (end = whole text).
size_t wkt_geometry_end(const WktText& w, const Parser& P) {
  const std::string& s = w.text;
  size_t i = 0;
  while (i < s.size()) {  // tag and dimension words ("POLYGON", "POINT Z", ... "EMPTY")
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
    if (j == i) break;
    const bool empty = upper(s.substr(i, j - i)) == "EMPTY";
    i = j;
    if (empty) return i;
  }
  if (i == s.size() || s[i] != '(') return s.size();
  int depth = 0;
  for (; i < s.size(); ++i) {
    if (s[i] == '(' && ++depth > kMaxWktNesting)
      P.fail(w.line_at(i), fmt::format("WKT nested deeper than {} levels of parentheses", kMaxWktNesting));
    if (s[i] == ')' && --depth == 0) return i + 1;
  }
  return s.size();
}

void refuse_wkt_trailing_text(const WktText& w, size_t end, const Parser& P) {
  const size_t k = w.text.find_first_not_of(" \t\r\n", end);
  if (k == std::string::npos) return;
  const size_t nl = w.text.find('\n', k);
  P.fail(w.line_at(k),
         fmt::format("unexpected text after the WKT geometry: '{}'", excerpt(std::string_view(w.text).substr(k, nl - k))));
}

/// Reads GEOS geometries into a MapFile, checking every GEOS call (each one reports failure
/// through its return value, leaving the outputs unset).
class WktTaker {
 public:
  WktTaker(MapFile& m, const Parser& P) : h_(geometry::geos_context()), m_(m), P_(P) {}

  void top(const GEOSGeometry* g) {
    const char z = GEOSHasZ_r(h_, g);
    if (z == 2) fail("unreadable WKT geometry (GEOSHasZ failed)");
    if (z == 1) fail("WKT has a third coordinate (Z or M); only 2-D maps are supported");
    const int type = type_of(g);
    if (type == GEOS_POLYGON) {
      polygon(g);
    } else if (type == GEOS_GEOMETRYCOLLECTION || type == GEOS_MULTIPOLYGON) {
      const int n = count(GEOSGetNumGeometries_r(h_, g), "GEOSGetNumGeometries");
      for (int i = 0; i < n; ++i) part(checked(GEOSGetGeometryN_r(h_, g, i), "GEOSGetGeometryN"));
    } else {
      fail("WKT must be a POLYGON or a GEOMETRYCOLLECTION of one POLYGON and points");
    }
    if (!m_.has_map) fail("WKT holds no polygon");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(fmt::format("{}: {}", P_.source(), what)); }
  template <class T>
  T* checked(T* p, const char* call) const {
    if (!p) fail(fmt::format("unreadable WKT geometry ({} failed)", call));
    return p;
  }
  int count(int n, const char* call) const {
    if (n < 0) fail(fmt::format("unreadable WKT geometry ({} failed)", call));
    return n;
  }
  int type_of(const GEOSGeometry* g) const { return count(GEOSGeomTypeId_r(h_, g), "GEOSGeomTypeId"); }
  bool is_empty(const GEOSGeometry* g) const {
    const char e = GEOSisEmpty_r(h_, g);
    if (e == 2) fail("unreadable WKT geometry (GEOSisEmpty failed)");
    return e == 1;
  }

  void part(const GEOSGeometry* g) {
    const int t = type_of(g);
    if (t == GEOS_POLYGON) {
      polygon(g);
    } else if (t == GEOS_POINT || t == GEOS_MULTIPOINT) {
      points(g);
    } else {
      // GEOSGeomType_r returns a string the caller owns (a fuzzer found it leaking here).
      char* name = GEOSGeomType_r(h_, g);
      const std::string type_name = name ? name : "unknown";
      if (name) GEOSFree_r(h_, name);
      fail(fmt::format("unsupported WKT part '{}'", type_name));
    }
  }

  // The ring's vertices without the closing repeat of the first one.
  Ring ring(const GEOSGeometry* lr, const std::string& what) const {
    if (is_empty(lr)) fail(fmt::format("WKT {} is EMPTY", what));
    try {
      return geometry::ring_from_geos(lr);
    } catch (const InputError& e) {
      fail(fmt::format("unreadable WKT geometry ({})", e.what()));
    }
  }

  void polygon(const GEOSGeometry* poly) {
    if (m_.has_map) fail("WKT holds more than one polygon");
    if (is_empty(poly)) fail("empty POLYGON");
    m_.border = ring(checked(GEOSGetExteriorRing_r(h_, poly), "GEOSGetExteriorRing"), "exterior ring");
    const int holes = count(GEOSGetNumInteriorRings_r(h_, poly), "GEOSGetNumInteriorRings");
    for (int i = 0; i < holes; ++i)
      m_.holes.push_back(
          ring(checked(GEOSGetInteriorRingN_r(h_, poly, i), "GEOSGetInteriorRingN"), fmt::format("hole {}", i + 1)));
    m_.has_map = true;
  }

  // POINT or MULTIPOINT; an empty point has no coordinates to visit, so it is refused (skipping
  // it would silently renumber the cities after it).
  void points(const GEOSGeometry* g) {
    const int n = count(GEOSGetNumGeometries_r(h_, g), "GEOSGetNumGeometries");
    if (n == 0) fail("WKT MULTIPOINT is EMPTY (every city needs coordinates)");
    for (int i = 0; i < n; ++i) {
      const GEOSGeometry* p = checked(GEOSGetGeometryN_r(h_, g, i), "GEOSGetGeometryN");
      if (is_empty(p)) fail(fmt::format("WKT city {} is an EMPTY point", m_.cities.size()));
      double x = 0, y = 0;
      if (!GEOSGeomGetX_r(h_, p, &x) || !GEOSGeomGetY_r(h_, p, &y)) fail("unreadable WKT geometry (GEOSGeomGetX/Y failed)");
      m_.cities.push_back({x, y});
    }
  }

  GEOSContextHandle_t h_;
  MapFile& m_;
  const Parser& P_;
};

MapFile parse_wkt(const std::vector<Line>& lines, const Parser& P) {
  using geometry::GeosGeom;
  WktText w = join_lines(lines);
  const size_t end = wkt_geometry_end(w, P);
  refuse_wkt_trailing_text(w, end, P);
  w.text.resize(end);
  GEOSContextHandle_t h = geometry::geos_context();
  GEOSWKTReader* rd = GEOSWKTReader_create_r(h);
  GeosGeom g(GEOSWKTReader_read_r(h, rd, w.text.c_str()));
  GEOSWKTReader_destroy_r(h, rd);
  if (!g) throw InputError(fmt::format("{}: malformed WKT", P.source()));
  MapFile m;
  m.format = FileFormat::Wkt;
  WktTaker(m, P).top(g.get());
  return m;
}

}  // namespace

MapFile parse_map_text(const std::string& text, const std::string& source, const FileFormat* force,
                       const grid::GridOptions& grid) {
  if (!force && grid::looks_like_map_yaml(text)) return read_grid_map(text, source, grid);
  Parser P(source);
  const std::vector<Line> lines = split_lines(text, source);
  if (lines.empty()) throw InputError(fmt::format("{}: file is empty", source));
  MapFile m;
  const std::string& first = lines[0].text;
  const std::string head_upper = upper(first.substr(0, std::min<size_t>(first.size(), 20)));
  const auto head = tokens(first);
  if (force) {
    switch (*force) {
      case FileFormat::MapPoints:
        m = parse_map_points(split_sections(lines, P), P);
        break;
      case FileFormat::Simple:
        m = parse_simple(split_sections(lines, P), P);
        break;
      case FileFormat::MtspInstance:
        if (head.size() != 3 || head[1] != "EUC_2D") P.fail(lines[0].number, "expected 'name EUC_2D m'");
        m = parse_instance(lines, P);
        break;
      case FileFormat::Tsplib:
        m = parse_tsplib(lines, P);
        break;
      case FileFormat::Wkt:
        m = parse_wkt(lines, P);
        break;
      case FileFormat::RosGrid:
        return read_grid_map(text, source, grid);
    }
  } else if (first.front() == '[') {
    const auto secs = split_sections(lines, P);
    bool faigl = false;
    for (const Section& s : secs) faigl |= (s.name == "MAP_POINTS" || s.name == "INFO" || s.name == "MAP_BORDER");
    m = faigl ? parse_map_points(secs, P) : parse_simple(secs, P);
  } else if (head_upper.rfind("POLYGON", 0) == 0 || head_upper.rfind("GEOMETRYCOLLECTION", 0) == 0 ||
             head_upper.rfind("MULTIPOLYGON", 0) == 0) {
    m = parse_wkt(lines, P);
  } else if (head.size() == 3 && head[1] == "EUC_2D") {
    m = parse_instance(lines, P);
  } else if (first.find(':') != std::string::npos || head_upper.rfind("NAME", 0) == 0 || head_upper.rfind("NODE_COORD", 0) == 0) {
    m = parse_tsplib(lines, P);
  } else {
    P.fail(lines[0].number, "unrecognised file format (expected a [SECTION] map, WKT, 'name EUC_2D m' instance or TSPLIB)");
  }
  m.source = source;
  to_local_frame(m);
  return m;
}

void to_local_frame(MapFile& m) {
  try {
    m.origin = geometry::to_local_frame(m.border, m.holes, m.cities);
  } catch (const InputError& e) {
    throw InputError(m.source + ": " + e.what());
  }
}

MapFile read_map_file(const std::string& path, const grid::GridOptions& grid) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const std::string text = read_text_file(path);
  MapFile m = ext == ".yaml" || ext == ".yml" ? read_grid_map(text, path, grid) : parse_map_text(text, path, nullptr, grid);
  // From the bytes read once: a pipe cannot be read again to hash it. A ROS map's hash (YAML and
  // image) is set by read_grid_map.
  if (m.sha256.empty()) m.sha256 = text::sha256_hex(text);
  return m;
}

std::vector<Point> read_cities_file(const std::string& path) {
  const std::string text = read_text_file(path);
  Parser P(path);
  std::vector<Point> out;
  for (const Line& l : split_lines(text, path)) {
    if (l.text.front() == '[') {  // a [CITIES] header is allowed, any other section is not a city list
      if (upper(l.text) != "[CITIES]")
        P.fail(l.number, fmt::format("unexpected section header '{}' in a city list (only [CITIES])", excerpt(l.text)));
      continue;
    }
    out.push_back(P.city(tokens(l.text), l.number));
  }
  if (out.empty()) throw InputError(fmt::format("{}: no cities", path));
  return out;
}

}  // namespace polymtsp::io
