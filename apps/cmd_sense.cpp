// polymtsp sense: sensing locations that see the whole map within a range (paper §6).
#include "cmd_sense.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "cli_common.hpp"
#include "polymtsp/io/map_writer.hpp"
#include "polymtsp/sensing/sensor_placement.hpp"
#include "polymtsp/solvers/solver.hpp"
#include "polymtsp/viz/render.hpp"

namespace polymtsp::cli {

namespace {

struct SenseOptions {
  double range = 0;
  std::string out, svg, png;
  std::string component = "all";
  bool check = false;
  bool quiet = false;  // no summary (warnings still go to stderr)
  int samples = 100000;
  uint64_t seed = 1;
  int width = 1000;
};

// --component: the free-space components `sense` covers: all, the largest (the one solve's
// default center depot lies in), or the one containing the point X,Y (map units, e.g. a depot).
// X,Y is in the file's coordinates (like --depot X,Y); the components are in the local frame.
std::vector<int> chosen_components(const std::string& spec, const sensing::Components& w, Point origin) {
  if (spec == "all") {
    std::vector<int> all(w.size());
    for (size_t c = 0; c < w.size(); ++c) all[c] = static_cast<int>(c);
    return all;
  }
  if (spec == "largest") return {0};
  const size_t comma = spec.find(',');
  Point p{};
  auto number = [&](size_t from, size_t to, double& v) {
    const auto [end, ec] = std::from_chars(spec.data() + from, spec.data() + to, v);
    return ec == std::errc() && end == spec.data() + to && std::isfinite(v);
  };
  if (comma == std::string::npos || !number(0, comma, p.x) || !number(comma + 1, spec.size(), p.y))
    throw InputError(fmt::format("bad --component '{}': expected all, largest or X,Y", spec));
  const int c = sensing::component_of(w, p - origin);
  if (c < 0) throw InputError(fmt::format("--component point ({}, {}) is outside the free space", p.x, p.y));
  return {c};
}

// "component 2 (area 12.5)", 1-based as the user reads it; area in world units^2.
std::string component_name(const sensing::Components& w, int c) {
  const double s = w[c]->domain().scale();
  return fmt::format("component {} (area {:.4g})", c + 1, w[c]->domain().area() * s * s);
}

// part / whole in percent with 4 decimals, never rounded to 0 or 100 when it is neither, so a
// check with one uncovered point cannot read "covered 100.0000 %".
std::string percent(int part, int whole) {
  const std::string s = fmt::format("{:.4f}", whole ? 100.0 * part / whole : 0.0);
  if (part > 0 && s == "0.0000") return "< 0.0001";
  if (part < whole && s == "100.0000") return "> 99.9999";
  return s;
}

int cmd_sense(const std::string& path, const SenseOptions& so, const CommonOptions& co) {
  if (!(std::isfinite(so.range) && so.range > 0))
    throw InputError(fmt::format("--range must be a positive number, got {}", so.range));
  io::Outputs outs;  // checked before any work, written at the end
  const int out_id = outs.add_file("--out", so.check ? std::string() : so.out);
  const int svg_id = outs.add_file("--svg", so.svg);
  const int png_id = outs.add_file("--png", so.png);
  outs.add_input("the map", path);
  outs.add_input("--cities", co.cities.value_or(""));
  std::FILE* report = report_stream(outs);
  std::string summary;
  if (so.check && so.component != "all")
    throw InputError("--component chooses what to place; --check always samples every component of the free space");
  LoadedMap m = load_map(path, co);
  outs.add_input("the map's image", m.file.image_file);
  if (!m.env)
    throw InputError(
        fmt::format("{}: sensing needs a map (a {} instance has no obstacles)", path, io::format_name(m.file.format)));
  const double scale = m.env->domain().scale();
  const double D = so.range / scale;  // map units
  const double radius = co.radius.value_or(m.file.robot_radius);
  const solvers::StopCondition clock;
  // All of W: the robot radius may have cut it into several components.
  std::vector<std::unique_ptr<mesh::Environment>> others;
  sensing::Components w{m.env.get()};
  for (auto& d : m.other_components) {
    others.push_back(std::make_unique<mesh::Environment>(std::move(d)));
    w.push_back(others.back().get());
  }
  const std::string split =
      fmt::format("the free space has {} separate components (robot radius {}; areas in world units^2)", w.size(), radius);
  viz::Scene sc;
  const bool pictures = outs.enabled(svg_id) || outs.enabled(png_id);
  sc.unit = world_unit(m.file);
  const std::optional<grid::GridMap> grid = pictures ? picture_grid(path, m.file, co) : std::nullopt;
  if (grid) {
    sc.grid = &*grid;
    sc.grid_offset = m.file.origin;
  }
  // Several components: draw the map itself, since the picture holds one domain.
  std::optional<geometry::Domain> whole_map;
  if (w.size() > 1 && pictures) whole_map.emplace(m.file.border, m.file.holes, scale);
  sc.domain = whole_map ? &*whole_map : &m.env->domain();
  if (so.check) {
    if (m.file.cities.empty()) throw InputError(fmt::format("{}: no sensing locations to check", path));
    // Named in the file's own coordinates (the map is held in its local frame, io::to_local_frame).
    for (size_t i = 0; i < m.file.cities.size(); ++i)
      if (sensing::component_of(w, m.file.cities[i]) < 0)
        throw InputError(fmt::format("location {} at ({}, {}) is outside the free space", i, m.file.cities[i].x + m.file.origin.x,
                                     m.file.cities[i].y + m.file.origin.y));
    const auto rep = sensing::check_coverage(w, m.file.cities, D, so.samples, so.seed);
    summary += fmt::format("{} locations, range {}: {} of {} random points of W uncovered ({} %), covered {} % ({:.2f} s)\n",
                           m.file.cities.size(), so.range, rep.uncovered, rep.samples, percent(rep.uncovered, rep.samples),
                           percent(rep.samples - rep.uncovered, rep.samples), clock.elapsed());
    std::vector<std::string> empty;
    for (size_t c = 0; c < w.size() && w.size() > 1; ++c) {
      const auto& cc = rep.components[c];
      summary += fmt::format("  {}: {} locations, {} of {} points uncovered\n", component_name(w, static_cast<int>(c)),
                             cc.locations, cc.uncovered, cc.samples);
      if (cc.locations == 0) empty.push_back(component_name(w, static_cast<int>(c)));
    }
    if (!empty.empty()) fmt::print(stderr, "polymtsp: warning: {}; no location in {}\n", split, fmt::join(empty, ", "));
    sc.cities = m.file.cities;
    sc.coverage_radii.assign(sc.cities.size(), D);
    if (pictures) sc.coverage_regions = sensing::visible_regions(w, sc.cities, D);
    sc.marks = rep.uncovered_points;
    sc.legend = {fmt::format("{} locations, d = {}", sc.cities.size(), so.range),
                 fmt::format("uncovered {} %", percent(rep.uncovered, rep.samples))};
  } else {
    if (so.out.empty()) throw InputError("sense needs --out PROBLEM (or --check)");
    const std::vector<int> chosen = chosen_components(so.component, w, m.file.origin);
    sensing::Components cw;
    for (int c : chosen) cw.push_back(w[c]);
    sensing::PlacementParams prm;
    prm.range = D;
    prm.seed = so.seed;
    const auto per = sensing::place_sensors(cw, prm);
    sensing::PlacementResult res;  // totals over the chosen components
    for (const auto& r : per) {
      res.locations.insert(res.locations.end(), r.locations.begin(), r.locations.end());
      res.targets += r.targets;
      res.candidates += r.candidates;
      res.removed_redundant += r.removed_redundant;
      res.swaps += r.swaps;
      res.refinement_added += r.refinement_added;
    }
    sensing::make_representable(w, res.locations, m.file.origin);  // as the file will hold them
    std::vector<std::pair<std::string, std::string>> info = {
        {"NAME", std::filesystem::path(path).stem().string() + fmt::format("_d{}", so.range)},
        {"SENSING_RANGE", fmt::format("{:.17g}", so.range)},
        {"ROBOT_RADIUS", fmt::format("{:.17g}", radius)},
        {"SEED", fmt::format("{}", so.seed)}};
    if (!m.file.world_unit.empty()) info.emplace_back("UNITS", m.file.world_unit);  // "m" of a ROS map carries over
    const std::string text = io::map_points_text(m.file.border, m.file.holes, res.locations, scale, info, m.file.origin);
    outs.set(out_id, text);
    if (w.size() > 1) {
      std::vector<std::string> covered, left;
      for (size_t i = 0; i < chosen.size(); ++i)
        covered.push_back(fmt::format("{}: {} location{}", component_name(w, chosen[i]), per[i].locations.size(),
                                      per[i].locations.size() == 1 ? "" : "s"));
      for (int c = 0; c < static_cast<int>(w.size()); ++c)
        if (std::find(chosen.begin(), chosen.end(), c) == chosen.end()) left.push_back(component_name(w, c));
      if (left.empty())
        fmt::print(stderr,
                   "polymtsp: warning: {}, each covered: {}; solve needs every city reachable from its depot, so sense "
                   "and solve one component at a time (--component largest or X,Y)\n",
                   split, fmt::join(covered, ", "));
      else
        fmt::print(stderr, "polymtsp: warning: {}; covered {}; not covered: {}\n", split, fmt::join(covered, ", "),
                   fmt::join(left, ", "));
    }
    summary = fmt::format(
        "{} sensing locations for range {} ({} targets, {} candidates, {} redundant removed, {} 2-for-1 swaps, {} added by "
        "refinement) in {:.2f} s -> {}\n",
        res.locations.size(), so.range, res.targets, res.candidates, res.removed_redundant, res.swaps, res.refinement_added,
        clock.elapsed(), so.out);
    sc.cities = res.locations;
    sc.coverage_radii.assign(sc.cities.size(), D);
    if (pictures) sc.coverage_regions = sensing::visible_regions(w, sc.cities, D);
    sc.legend = {fmt::format("{} locations", sc.cities.size()), fmt::format("range d = {}", so.range)};
  }
  sc.title = std::filesystem::path(path).filename().string();
  if (outs.enabled(svg_id)) outs.set(svg_id, viz::render_picture(sc, viz::ImageFormat::Svg, so.width));
  if (outs.enabled(png_id)) outs.set(png_id, viz::render_picture(sc, viz::ImageFormat::Png, so.width));
  outs.commit();
  if (!so.quiet) fmt::print(report, "{}", summary);  // only once the files are really there
  return 0;
}

}  // namespace

void add_sense_commands(CLI::App& app, Commands& cmds) {
  auto sen = std::make_shared<SenseOptions>();
  auto path = std::make_shared<std::string>();
  auto co = std::make_shared<CommonOptions>();
  auto* sense = app.add_subcommand("sense", "sensing locations that see all of the map within range d");
  sense->add_option("MAP", *path, "map file (with --check: a problem file whose cities are the locations)")->required();
  add_real(sense, "--range", sen->range, RealRange::Positive, "visibility range d in world units (> 0)")->required();
  sense->add_option("--out", sen->out, "write the problem (MAP_POINTS_CITY_POINTS) here ('-': standard output)");
  sense->add_flag("--quiet,-q", sen->quiet, "print nothing on success (warnings still)");
  sense
      ->add_option("--component", sen->component,
                   "free-space components to cover when the robot radius splits W: all (default; warns, since solve "
                   "needs one), largest (the one solve's center depot uses), or X,Y (the one containing that point, map "
                   "units)")
      ->capture_default_str();
  sense->add_flag("--check", sen->check, "check the coverage of the file's cities instead of placing");
  add_integer(sense, "--samples", sen->samples, 1, sensing::kMaxCheckSamples, "random points for --check")->default_str("100000");
  add_integer(sense, "--seed", sen->seed, uint64_t{0}, kSeedMax, "random seed")->default_str("1");
  sense->add_option("--svg", sen->svg, "picture of locations and coverage (SVG)");
  sense->add_option("--png", sen->png, "picture of locations and coverage (PNG)");
  add_integer(sense, "--width", sen->width, 100, 8000, "picture width in pixels")->default_str("1000");
  add_common(sense, *co, false);
  cmds.push_back({sense, [=] { return cmd_sense(*path, *sen, *co); }});
}

}  // namespace polymtsp::cli
