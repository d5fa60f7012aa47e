#include "cmd_grid.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/io/map_writer.hpp"
#include "polymtsp/io/output_file.hpp"
#include "polymtsp/io/wkt_writer.hpp"
#include "polymtsp/viz/grid_image.hpp"

namespace polymtsp::cli {

namespace {

enum class PolygonFormat { Txt, Wkt };

PolygonFormat format_of(const std::string& out) {
  if (out == "-") return PolygonFormat::Txt;  // standard output: the project's own format
  const std::string ext = std::filesystem::path(out).extension().string();
  if (ext == ".txt") return PolygonFormat::Txt;
  if (ext == ".wkt") return PolygonFormat::Wkt;
  throw InputError(
      fmt::format("--out {}: the polygon is written as .txt (MAP_POINTS) or .wkt; other extensions are not known", out));
}

}  // namespace

int cmd_import_grid(const ImportGridOptions& o) {
  if (o.out.empty()) throw InputError("import-grid needs --out MAP.txt or MAP.wkt");
  const PolygonFormat fmt_out = format_of(o.out);
  io::Outputs outs;  // checked before any work, written at the end
  const int out_id = outs.add_file("--out", o.out);
  const int png_id = outs.add_file("--png", o.png);
  outs.add_input("the map", o.map);
  const grid::GridMap g = grid::import_grid_map(io::read_text_file(o.map), o.map, o.grid);
  outs.add_input("the map's image", g.yaml.image_path);
  const io::MapFile m = io::grid_map_file(g, o.map);
  for (const auto& w : m.warnings) fmt::print(stderr, "polymtsp: warning: {}\n", w);
  const geometry::Domain d = problem::map_domain(io::problem_input(m));  // the polygon must be a valid map
  const std::string name = std::filesystem::path(o.map).stem().string();
  const std::string text =
      fmt_out == PolygonFormat::Txt
          ? io::map_points_text(m.border, m.holes, {}, 1.0,
                                {{"NAME", name},
                                 {"SOURCE", "ROS map_server grid " + std::filesystem::path(o.map).filename().string()},
                                 {"UNITS", "m"}},
                                m.origin)
          : io::polygon_wkt(m.border, m.holes, m.origin);
  outs.set(out_id, text);
  if (outs.enabled(png_id)) outs.set(png_id, viz::render_grid_picture(g, o.width));
  outs.commit();
  if (o.quiet) return 0;
  std::FILE* report = outs.uses_stdout() ? stderr : stdout;
  const grid::GridReport& r = g.report;
  fmt::print(report,
             "{}: {} x {} pixels at {} m, {} free; {} obstacle specks removed, {} diagonal contacts split; {} vertices, {} after "
             "simplification (tolerance {} m); free area {:.3f} m^2 (pixels {:.3f} m^2); {} holes -> {}\n",
             o.map, r.width, r.height, r.resolution, r.free_pixels, r.specks_removed, r.pinches, r.vertices_traced, r.vertices,
             r.simplify, d.area(), r.region_area, d.holes().size(), o.out);
  return 0;
}

void add_grid_commands(CLI::App& app, Commands& cmds) {
  auto ig = std::make_shared<ImportGridOptions>();
  auto depot = std::make_shared<std::string>();
  auto* importc = app.add_subcommand("import-grid", "ROS map_server map (YAML + PGM/PNG) -> polygon map file (.txt or .wkt)");
  importc->add_option("MAP", ig->map, "map_server YAML")->required();
  importc->add_option("--out", ig->out, "write the polygon: MAP.txt (MAP_POINTS) or MAP.wkt ('-': standard output, MAP_POINTS)")
      ->required();
  importc->add_option("--png", ig->png, "draw the polygon over the grid (PNG)");
  importc->add_flag("--quiet,-q", ig->quiet, "print nothing on success (warnings still)");
  add_integer(importc, "--width", ig->width, 100, 8000, "picture width in pixels")->default_str("1000");
  importc->add_option("--depot", *depot, "X,Y (metres, map frame): keep the free component holding it (default: the largest)");
  add_grid_options(importc, ig->grid);
  cmds.push_back({importc, [ig, depot] {
                    CommonOptions co;
                    co.depot = *depot;
                    ImportGridOptions o = *ig;
                    o.grid.depot = co.grid_options().depot;
                    return cmd_import_grid(o);
                  }});
}

}  // namespace polymtsp::cli
