// polymtsp info, render and distances: what a map is, how it looks, and its exact distances.
#include "cmd_map.hpp"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/problem/plan_json.hpp"
#include "polymtsp/text/utf8.hpp"
#include "polymtsp/viz/render.hpp"

namespace polymtsp::cli {

namespace {

// info refuses what solve would refuse: a city outside the free space W (obstacles grown by the
// robot radius). Counts them all, names the first. Cities in a smaller component of W are in W.
void check_cities_in_free_space(const LoadedMap& m, const std::string& path) {
  const auto& cities = m.file.cities;
  size_t bad = 0, first = 0;
  for (size_t i = 0; i < cities.size(); ++i) {
    if (m.env->locate(cities[i]) >= 0) continue;  // O(1) bucket grid; the other components only when needed
    bool inside = false;
    for (const auto& comp : m.other_components) inside = inside || comp.locate(cities[i]) != geometry::PointLocation::Outside;
    if (inside) continue;
    if (bad++ == 0) first = i;
  }
  if (bad == 0) return;
  const std::string where = m.robot_radius > 0
                                ? fmt::format("inside an obstacle or within the robot radius {} of one", m.robot_radius)
                                : "outside the free space";
  throw InputError(fmt::format("{}: {} of {} cities {} {} (first: city {} at ({}, {}))", path, bad, cities.size(),
                               bad == 1 ? "is" : "are", where, first, cities[first].x + m.file.origin.x,
                               cities[first].y + m.file.origin.y));
}

int cmd_info(const std::string& path, bool json, const CommonOptions& co) {
  LoadedMap m = load_map(path, co);
  if (!m.env)
    throw InputError(fmt::format("{}: not a map (a {} instance has no obstacles)", path, io::format_name(m.file.format)));
  check_cities_in_free_space(m, path);
  const auto& d = m.env->domain();
  const auto& P = m.env->partition();
  const double s = d.scale();
  nlohmann::json j = {
      {"file", text::escape_invalid_utf8(path)},  // file names need not be UTF-8; JSON must be
      {"format", io::format_name(m.file.format)},
      {"vertices", d.vertex_count()},
      {"holes", d.holes().size()},
      {"cells", P.cell_count()},
      {"triangles", P.triangle_count()},
      {"triangulation", P.triangulation_method() == mesh::TriangulationMethod::GeosConstrained ? "geos-cdt" : "delaunay+flips"},
      {"reflex_vertices", P.reflex_count()},
      {"area", d.area() * s * s},
      {"width", (d.max_x() - d.min_x()) * s},
      {"height", (d.max_y() - d.min_y()) * s},
      {"scale", s},
      {"cities", m.file.cities.size()},
      {"components", m.components},
      {"removed_duplicates", d.cleanup().duplicate_vertices},
      {"removed_collinear", d.cleanup().collinear_vertices}};
  if (const auto& g = m.file.grid)
    j["grid"] = {{"width", g->width},
                 {"height", g->height},
                 {"resolution", g->resolution},
                 {"pixels", g->pixels},
                 {"free_pixels", g->free_pixels},
                 {"region_pixels", g->region_pixels},
                 {"region_area", g->region_area},
                 {"polygon_area", g->polygon_area},
                 {"vertices_traced", g->vertices_traced},
                 {"vertices_simplified", g->vertices},
                 {"simplify", g->simplify},
                 {"specks_removed", g->specks_removed},
                 {"dropped_free_pixels", g->dropped_free_pixels},
                 {"pinches", g->pinches}};
  if (json) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  fmt::print("map        {} ({})\n", path, io::format_name(m.file.format));
  fmt::print("size       {:.3f} x {:.3f} (world units)\n", j["width"].get<double>(), j["height"].get<double>());
  fmt::print("area       {:.3f}\n", j["area"].get<double>());
  fmt::print("vertices   {} (reflex {}; removed {} duplicate, {} collinear)\n", d.vertex_count(), P.reflex_count(),
             d.cleanup().duplicate_vertices, d.cleanup().collinear_vertices);
  fmt::print("holes      {}\n", d.holes().size());
  fmt::print("cells      {} (from {} triangles)\n", P.cell_count(), P.triangle_count());
  fmt::print("cities     {}\n", m.file.cities.size());
  if (const auto& g = m.file.grid) {
    fmt::print(
        "grid       {} x {} = {} pixels at {} m; {} free, {} in the polygon's component (+ specks); {} free pixels of "
        "other components dropped\n",
        g->width, g->height, g->pixels, g->resolution, g->free_pixels, g->region_pixels, g->dropped_free_pixels);
    fmt::print(
        "polygon    free area {:.3f} m^2 vs pixels {:.3f} m^2 ({:+.2f} %); vertices {} traced, {} after simplification "
        "({} m); {} obstacle specks removed, {} diagonal contacts split\n",
        g->polygon_area, g->region_area, 100.0 * (g->polygon_area / g->region_area - 1), g->vertices_traced, g->vertices,
        g->simplify, g->specks_removed, g->pinches);
  }
  if (m.components > 1) fmt::print("components {} (largest shown)\n", m.components);
  return 0;
}

// The tours of a plan.json, drawn over the map (the partition is left out so the tours show).
// The plan is in the file's own coordinates, the map in its local frame (io::to_local_frame).
// Goals for the visit-order labels: the plan's own (version 2), else its city positions in the
// map's list (a --force'd plan may name positions the map lacks: those are left out).
void add_plan(viz::Scene& sc, const problem::PlanFile& plan, const std::vector<Point>& cities, Point origin) {
  sc.partition = nullptr;
  sc.depot = plan.depot - origin;
  for (size_t i = 0; i < plan.tours.size(); ++i) {
    sc.tours.push_back(plan.tours[i].path);
    for (Point& p : sc.tours.back()) p = p - origin;
    auto& goals = sc.tour_goals.emplace_back();
    if (!plan.tours[i].goals.empty())
      for (const Point& g : plan.tours[i].goals) goals.push_back(g - origin);
    else
      for (int c : plan.tours[i].cities)
        if (c >= 0 && static_cast<size_t>(c) < cities.size()) goals.push_back(cities[c]);
    sc.tour_labels.push_back(
        fmt::format("robot {}: {:.2f} ({} cities)", i + 1, plan.tours[i].length, plan.tours[i].cities.size()));
  }
  sc.legend.push_back(fmt::format("{}: L = {:.3f}", plan.solver, plan.max_length));
  if (plan.format_version >= 3) {  // a fleet: each robot's start and fixed end (docs/FLEET.md)
    for (const problem::PlanTour& t : plan.tours) {
      sc.robot_starts.push_back(t.start - origin);
      const bool fixed = t.end && !geometry::same_coordinates(*t.end, t.start);
      sc.robot_ends.push_back(fixed ? std::optional<Point>(*t.end - origin) : std::nullopt);
    }
    sc.legend.push_back(fmt::format("longest time = {:.3f} s{}", plan.max_time, plan.feasible ? "" : " (infeasible)"));
  }
}

int cmd_render(const std::string& path, const std::string& svg, const std::string& png, const std::string& plan_path, int width,
               bool force, bool labels, const CommonOptions& co) {
  if (svg.empty() && png.empty()) throw InputError("render needs --svg FILE or --png FILE");
  if (labels && plan_path.empty()) throw InputError("--labels numbers the goals of a plan's tours: it needs --plan");
  io::Outputs outs;
  const int svg_id = outs.add_file("--svg", svg);
  const int png_id = outs.add_file("--png", png);
  outs.add_input("the map", path);
  outs.add_input("--plan", plan_path);
  std::optional<problem::PlanFile> plan;
  if (!plan_path.empty()) plan = problem::plan_from_json(io::read_text_file(plan_path), plan_path);
  LoadedMap m = load_map(path, co);
  outs.add_input("the map's image", m.file.image_file);
  if (plan && !plan->map_sha256)
    fmt::print(stderr, "polymtsp: warning: {} records no map SHA-256 (format version {}), so it is not checked against {}\n",
               plan_path, plan->format_version, path);
  if (plan && !force)
    if (const auto why = problem::plan_map_mismatch(*plan, m.file.sha256))
      throw InputError(fmt::format("{}: {}, not for {} (SHA-256 {}...); --force draws it anyway", plan_path, *why, path,
                                   m.file.sha256.substr(0, 12)));
  viz::Scene sc;
  if (m.env) {
    sc.domain = &m.env->domain();
    sc.partition = &m.env->partition();
  }
  sc.cities = m.file.cities;
  sc.title = std::filesystem::path(path).filename().string();
  sc.unit = world_unit(m.file);
  const std::optional<grid::GridMap> grid = picture_grid(path, m.file, co);
  if (grid) {
    sc.grid = &*grid;
    sc.grid_offset = m.file.origin;
  }
  if (m.env)
    sc.legend = {fmt::format("v = {}, h = {}", m.env->domain().vertex_count(), m.env->domain().holes().size()),
                 fmt::format("cells r = {}", m.env->partition().cell_count()), fmt::format("cities n = {}", sc.cities.size())};
  if (plan) add_plan(sc, *plan, m.file.cities, m.file.origin);
  sc.labels = labels;
  if (outs.enabled(svg_id)) outs.set(svg_id, viz::render_picture(sc, viz::ImageFormat::Svg, width));
  if (outs.enabled(png_id)) outs.set(png_id, viz::render_picture(sc, viz::ImageFormat::Png, width));
  outs.commit();
  return 0;
}

int cmd_distances(const std::string& path, bool csv, const CommonOptions& co) {
  problem::ProblemOptions po = co.to_problem();
  po.progress = preprocess_progress(false);
  io::MapFile file = read_map(path, co);
  print_warnings(file);
  // Cities in input order, no depot: take city 0 as the depot so no extra city is added.
  po.depot = problem::DepotRule::InputCity;
  po.depot_city = 0;
  po.node_queries = [](int) { return false; };  // city distances only: huge maps keep no vertex values
  const problem::Problem pr = io::problem_from_file(std::move(file), po, co.cities);
  const int n = static_cast<int>(pr.input_cities().size());
  std::string out;
  if (!csv) out += fmt::format("# {} cities, exact shortest collision-free distances in world units (scale {})\n", n, pr.scale());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (j) out += csv ? "," : " ";
      out += fmt::format("{:.17g}", pr.oracle().city_distance(pr.oracle_index(i), pr.oracle_index(j)) * pr.scale());
    }
    out += "\n";
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

struct MapArgs {
  std::string path, svg, png, plan;
  bool json = false, csv = false, force = false, labels = false;
  int width = 1000;
  CommonOptions co;
};

}  // namespace

void add_map_commands(CLI::App& app, Commands& cmds) {
  auto a = std::make_shared<MapArgs>();
  auto* info = app.add_subcommand("info", "map statistics (paper Table 1: v, h, r, area, size)");
  info->add_option("MAP", a->path, "map file")->required();
  info->add_flag("--json", a->json, "one JSON object");
  add_common(info, a->co, false);
  cmds.push_back({info, [a] { return cmd_info(a->path, a->json, a->co); }});

  auto* render = app.add_subcommand("render", "picture of a map, its partition and cities, or of a plan");
  render->add_option("MAP", a->path, "map or problem file")->required();
  render->add_option("--plan", a->plan, "draw the tours of this plan.json");
  render->add_option("--svg", a->svg, "write SVG ('-': standard output)");
  render->add_option("--png", a->png, "write PNG ('-': standard output)");
  render->add_flag("--force", a->force, "draw a plan even if it records another map's SHA-256");
  render->add_flag("--labels", a->labels, "number each goal by its visit order in its tour (with --plan)");
  add_integer(render, "--width", a->width, 100, 8000, "picture width in pixels")->default_str("1000");
  add_common(render, a->co, false);
  cmds.push_back({render, [a] { return cmd_render(a->path, a->svg, a->png, a->plan, a->width, a->force, a->labels, a->co); }});

  auto* dist = app.add_subcommand("distances", "exact geodesic city-city matrix (world units, input order)");
  dist->add_option("PROBLEM", a->path, "map with cities, or instance file")->required();
  dist->add_flag("--csv", a->csv, "n lines of n comma-separated numbers, nothing else");
  add_common(dist, a->co, true);
  cmds.push_back({dist, [a] { return cmd_distances(a->path, a->csv, a->co); }});
}

}  // namespace polymtsp::cli
