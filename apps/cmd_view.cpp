// polymtsp view: one self-contained HTML page of a plan over its map (issue 17).
#include "cmd_view.hpp"

#include <filesystem>

#include "polymtsp/io/output_file.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/problem/plan_json.hpp"
#include "polymtsp/viz/html_viewer.hpp"

namespace polymtsp::cli {

namespace {

struct ViewArgs {
  std::string plan, map, out, title, frames;
  bool force = false;
  CommonOptions co;
};

// The map in its file's own coordinates (the plan's), refused when the plan records another
// map's SHA-256 (as render --plan does) unless --force.
viz::ViewerMap viewer_map(const ViewArgs& a, const problem::PlanFile& plan, std::optional<grid::GridMap>& grid,
                          io::Outputs& outs) {
  io::MapFile f = read_map(a.map, a.co);
  outs.add_input("the map's image", f.image_file);
  print_warnings(f);
  if (!plan.map_sha256)
    fmt::print(stderr, "polymtsp: warning: {} records no map SHA-256 (format version {}), so it is not checked against {}\n",
               a.plan, plan.format_version, a.map);
  if (!a.force)
    if (const auto why = problem::plan_map_mismatch(plan, f.sha256))
      throw InputError(fmt::format("{}: {}, not for {} (SHA-256 {}...); --force shows it anyway", a.plan, *why, a.map,
                                   f.sha256.substr(0, 12)));
  viz::ViewerMap m;
  auto shift = [&](std::vector<Point> pts) {
    for (Point& p : pts) p = p + f.origin;
    return pts;
  };
  if (f.has_map) {
    m.border = shift(f.border);
    for (const auto& h : f.holes) m.holes.push_back(shift(h));
  }
  m.cities = shift(f.cities);
  grid = picture_grid(a.map, f, a.co);
  if (grid) m.grid = &*grid;
  return m;
}

// --frames: solve --frames DIR's frames.json, given as the file or as DIR.
std::string frames_file(const std::string& given) {
  return std::filesystem::is_directory(given) ? (std::filesystem::path(given) / "frames.json").string() : given;
}

int cmd_view(const ViewArgs& a) {
  io::Outputs outs;
  const int out_id = outs.add_file("--out", a.out);
  outs.add_input("the plan", a.plan);
  outs.add_input("--map", a.map);
  const std::string frames_path = a.frames.empty() ? std::string() : frames_file(a.frames);
  outs.add_input("--frames", frames_path);
  const std::string text = io::read_text_file(a.plan);
  nlohmann::json doc;
  try {
    doc = parse_json_document(text);
  } catch (const InputError&) {
    problem::plan_from_json(text, a.plan);  // throws the reader's own message for bad JSON
    throw;
  }
  const problem::PlanFile plan = problem::plan_from_json(doc, a.plan);
  std::optional<grid::GridMap> grid;
  std::optional<viz::ViewerMap> map;
  if (!a.map.empty()) map = viewer_map(a, plan, grid, outs);
  std::optional<viz::Frames> frames;
  if (!frames_path.empty()) frames = viz::frames_from_json(io::read_text_file(frames_path), frames_path);
  const std::string title = a.title.empty() ? std::filesystem::path(a.plan).filename().string() : a.title;
  outs.set(out_id, viz::plan_viewer_html(doc, a.plan, map ? &*map : nullptr, title, frames ? &*frames : nullptr));
  outs.commit();
  return 0;
}

}  // namespace

void add_view_commands(CLI::App& app, Commands& cmds) {
  auto a = std::make_shared<ViewArgs>();
  auto* view = app.add_subcommand("view", "interactive HTML page of a plan: routes, goals, legend, animation");
  view->add_option("PLAN", a->plan, "plan.json (from solve --out)")->required();
  view->add_option("--map", a->map, "the map or problem file the plan was made for (drawn under the routes)");
  view->add_option("--out", a->out, "write the HTML page ('-': standard output)")->required();
  view->add_option("--title", a->title, "page title (default: the plan's file name)");
  view->add_option("--frames", a->frames,
                   "frames.json of solve --frames DIR (or DIR): an epoch slider shows the SOM rings (paper Fig. 5)");
  view->add_flag("--force", a->force, "show a plan even if it records another map's SHA-256");
  add_grid_options(view, a->co.grid);
  cmds.push_back({view, [a] { return cmd_view(*a); }});
}

}  // namespace polymtsp::cli
