// The map_server hook of the map readers: a grid import as the MapFile every command reads.
#include <filesystem>

#include "polymtsp/io/map_file.hpp"
#include "polymtsp/text/sha256.hpp"

namespace polymtsp::io {

namespace {
// map_server maps are in metres (REP 103).
constexpr std::string_view kRosWorldUnit = "m";
}  // namespace

MapFile grid_map_file(const grid::GridMap& g, const std::string& source) {
  MapFile m;
  m.format = FileFormat::RosGrid;
  m.source = source;
  m.name = std::filesystem::path(source).stem().string();
  m.scale = 1.0;  // metres: plan coordinates go straight to the robot
  m.world_unit = std::string(kRosWorldUnit);
  m.has_map = true;
  m.border = g.border;
  m.holes = g.holes;
  m.warnings = g.warnings;
  m.grid = g.report;
  to_local_frame(m);
  return m;
}

MapFile read_grid_map(const std::string& yaml_text, const std::string& source, const grid::GridOptions& opt) {
  const grid::GridMap g = grid::import_grid_map(yaml_text, source, opt);
  MapFile m = grid_map_file(g, source);
  m.image_file = g.yaml.image_path;
  std::string bytes;  // the YAML followed by its image (appended: GCC 12 misreports `a + b` here)
  bytes.reserve(yaml_text.size() + g.image_bytes.size());
  bytes.append(yaml_text).append(g.image_bytes);
  m.sha256 = text::sha256_hex(bytes);
  return m;
}

}  // namespace polymtsp::io
