#pragma once
// polymtsp import-grid: a ROS map_server map -> the polygon as a map file (.txt or .wkt), and
// optionally a picture of the grid with the polygon over it.
#include <string>

#include "cli_common.hpp"
#include "polymtsp/grid/grid_map.hpp"

namespace polymtsp::cli {

struct ImportGridOptions {
  std::string map;     ///< the map_server YAML
  std::string out;     ///< .txt (MAP_POINTS) or .wkt
  std::string png;     ///< optional picture
  int width = 1000;    ///< picture width, pixels
  bool quiet = false;  ///< no summary (warnings still go to stderr)
  grid::GridOptions grid;
};

/// Imports, validates the polygon as a Domain, writes the outputs (all or none) and prints a
/// summary unless quiet (on stdout, or stderr when an output is stdout). Throws InputError for bad input or outputs.
int cmd_import_grid(const ImportGridOptions& o);

/// Registers `import-grid`.
void add_grid_commands(CLI::App& app, Commands& cmds);

}  // namespace polymtsp::cli
