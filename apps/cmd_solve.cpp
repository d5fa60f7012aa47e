// polymtsp solve and solvers: plan through the facade (polymtsp/plan.hpp); the solver flags come
// from the registry's parameter schemas.
#include "cmd_solve.hpp"

#include <fmt/ranges.h>

#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_common.hpp"
#include "cmd_export.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/plan.hpp"
#include "polymtsp/problem/fleet.hpp"
#include "polymtsp/viz/html_viewer.hpp"
#include "polymtsp/viz/plan_scene.hpp"
#include "polymtsp/viz/render.hpp"

namespace polymtsp::cli {

namespace {

struct SolveOptions {
  std::string path;
  int robots = 0;
  std::string solver = PlanRequest{}.solver;
  uint64_t seed = 1;
  std::optional<double> time_limit;
  std::string out, svg, png, frames, waypoints;
  bool no_time = false;
  bool progress = false;
  bool quiet = false;
  bool labels = false;
  int width = 1000;
  std::map<std::string, std::string> solver_flags;  ///< parameter key -> text given on the command line
  problem::FleetLists fleet_lists;                  ///< --starts, --ends, --max-length, --speeds
  std::string fleet_file;                           ///< --fleet
  CommonOptions co;
};

// The fleet the flags state (docs/FLEET.md), or none: --robots robots at the depot. Also sets
// so.robots to the fleet's size when --robots was not given.
std::optional<problem::Fleet> fleet_of_flags(SolveOptions& so) {
  auto& lists = so.fleet_lists;
  lists.prefix = "--";
  if (!so.fleet_file.empty()) {
    if (problem::any_set(lists))
      throw InputError("--fleet states every robot: it cannot be combined with --starts, --ends, --max-length or --speeds");
    problem::Fleet f = problem::fleet_from_json(io::read_text_file(so.fleet_file), so.fleet_file);
    if (so.robots == 0) so.robots = static_cast<int>(f.robots.size());
    if (so.robots != static_cast<int>(f.robots.size()))
      throw InputError(fmt::format("--robots {} does not match the {} robots of {}", so.robots, f.robots.size(), so.fleet_file));
    return f;
  }
  if (!problem::any_set(lists)) {
    if (so.robots == 0) throw InputError("--robots is required (see polymtsp solve --help)");
    return std::nullopt;
  }
  if (so.robots > 0) lists.robots = so.robots;
  problem::Fleet f = problem::fleet_from_lists(lists);
  so.robots = static_cast<int>(f.robots.size());
  return f;
}

std::string flag_of(const std::string& key) {
  std::string f = "--" + key;
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

// The chosen solver's parameters from the flags given, as the registry's schema types them.
// Flags of other solvers' parameters are refused naming the flag (the library names keys).
nlohmann::json solver_params(const solvers::SolverInfo& s, const std::map<std::string, std::string>& given) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [key, text] : given) {
    const solvers::ParamSpec* p = solvers::find_param(s, key);
    if (!p) {
      std::vector<std::string> own;
      for (const auto& q : s.params) own.push_back(flag_of(q.key));
      throw InputError(fmt::format("{} does not apply to solver {} (its options: {})", flag_of(key), s.name,
                                   own.empty() ? "none" : fmt::format("{}", fmt::join(own, ", "))));
    }
    switch (p->type) {
      case solvers::ParamType::Integer:
        params[key] = parse_integer_option<int>(flag_of(key), text, static_cast<int>(p->min), static_cast<int>(p->max));
        break;
      case solvers::ParamType::Real: {
        const double v = parse_real_option(flag_of(key), text, RealRange::NonNegative);
        if (v < p->min || v > p->max)
          throw InputError(fmt::format("{} must be in [{}, {}], got {}", flag_of(key), p->min, p->max, text));
        params[key] = v;
        break;
      }
      case solvers::ParamType::Choice:
        if (std::find(p->choices.begin(), p->choices.end(), text) == p->choices.end())
          throw InputError(fmt::format("{} must be {}, got {}", flag_of(key), fmt::join(p->choices, " or "), text));
        params[key] = text;
        break;
    }
  }
  return params;
}

// What solve adds to every picture: the world unit, the grid under the map (ROS maps), labels.
struct PictureBase {
  std::string unit = "units";
  std::optional<grid::GridMap> grid;
  Point origin{};
  bool labels = false;
};

viz::Scene with_base(viz::Scene sc, const PictureBase& pb) {
  sc.unit = pb.unit;
  sc.labels = pb.labels;
  if (pb.grid) {
    sc.grid = &*pb.grid;
    sc.grid_offset = pb.origin;
  }
  return sc;
}

// One picture per observed iteration of the rings (paper Fig. 5) into the --frames folder.
viz::Scene frame_scene(const problem::Problem& pr, const PictureBase& pb, const std::string& solver, const solvers::Snapshot& s) {
  viz::Scene sc = with_base(viz::problem_scene(pr), pb);
  sc.title = fmt::format("{} epoch {}", solver, s.iteration);
  for (const auto& r : *s.rings) {
    std::vector<Point> pts;
    for (const auto& v : r) pts.push_back(v.p);
    sc.nodes.push_back(std::move(pts));
  }
  sc.legend = {fmt::format("G = {:.4g}", s.gain), fmt::format("error = {:.4g}", s.error)};
  return sc;
}

// One epoch for --frames DIR/frames.json, in the input's coordinates (as plan.json's).
viz::Frame frame_record(const problem::Problem& pr, const solvers::Snapshot& s) {
  viz::Frame f{s.iteration, s.gain, s.error, {}};
  for (const auto& r : *s.rings) {
    std::vector<Point> pts;
    for (const auto& v : r) pts.push_back(v.p + pr.origin());
    f.rings.push_back(std::move(pts));
  }
  return f;
}

// plan(), with request errors naming the command line's flags instead of the request's fields.
Plan plan_with_flags(const Problem& pr, const PlanRequest& rq) {
  try {
    return plan(pr, rq);
  } catch (const InputError& e) {
    if (e.field().empty()) throw;
    throw InputError(flag_of(e.field()) + std::string(e.what()).substr(e.field().size()));
  }
}

int cmd_solve(SolveOptions& so) {
  // Request errors (solver, its flags, --frames, the memory limit's variable) come before any file
  // is read.
  (void)problem::memory_limit_mb();
  const solvers::SolverInfo& solver = solvers::find_solver(so.solver);
  const bool robots_given = so.robots > 0;
  std::optional<problem::Fleet> fleet = fleet_of_flags(so);
  PlanRequest rq;
  rq.robots = fleet && !robots_given ? 0 : so.robots;  // 0: the fleet's size (its messages then name the fleet)
  rq.solver = so.solver;
  rq.seed = so.seed;
  rq.time_limit = so.time_limit;
  rq.params = solver_params(solver, so.solver_flags);
  if (!so.frames.empty() && !solver.reports_rings) {
    std::vector<std::string> with;
    for (const auto& s : solvers::registry())
      if (s.reports_rings) with.push_back(s.name);
    throw InputError(
        fmt::format("--frames needs a solver that reports its rings ({}), not {}", fmt::join(with, ", "), so.solver));
  }
  if (so.labels && so.svg.empty() && so.png.empty())
    throw InputError("--labels numbers the goals in the plan's picture: it needs --svg or --png");
  // Every output is checked before the preprocessing starts, and written only at the end.
  io::Outputs outs;
  const int out_id = outs.add_file("--out", so.out);
  const int svg_id = outs.add_file("--svg", so.svg);
  const int png_id = outs.add_file("--png", so.png);
  const int frames_id = outs.add_directory("--frames", so.frames);
  const WaypointsOutput waypoints(outs, so.waypoints);
  outs.add_input("the problem", so.path);
  outs.add_input("--cities", so.co.cities.value_or(""));
  outs.add_input("--fleet", so.fleet_file);
  std::FILE* report = report_stream(outs);
  const paths::ProgressFn progress = so.progress || !so.quiet ? preprocess_progress(so.progress) : paths::ProgressFn{};
  io::MapFile file;
  paths::run_stage(progress, paths::PreprocessStage::ReadMap, [&] { file = read_map(so.path, so.co); });
  outs.add_input("the map's image", file.image_file);
  print_warnings(file);
  PictureBase pb;
  pb.unit = world_unit(file);
  pb.origin = file.origin;
  pb.labels = so.labels;
  if (outs.enabled(svg_id) || outs.enabled(png_id) || outs.enabled(frames_id)) pb.grid = picture_grid(so.path, file, so.co);
  problem::ProblemOptions po = so.co.to_problem();
  // Large maps then keep only the fields the solver reads.
  po.node_queries = [&rq](int goals) { return solvers::any_node_queries({{rq.solver, rq.params}}, goals); };
  po.fleet = std::move(fleet);
  po.progress = progress;
  const problem::Problem pr = io::problem_from_file(std::move(file), po, so.co.cities);
  std::vector<viz::Frame> frames;  // for DIR/frames.json, written with the pictures
  // hgs reports every offspring (thousands per second on small problems): its progress line is
  // printed when the best plan improves, else at most once a second.
  double printed_best = -1, printed_at = -1;
  rq.observer = [&](const solvers::Snapshot& s) {
    if (so.progress && s.rings) {
      fmt::print(stderr, "epoch {:3d}  G = {:.4g}  error = {:.6g}  ({:.2f} s)\n", s.iteration, s.gain, s.error, s.elapsed_s);
    } else if (so.progress && (s.best != printed_best || s.elapsed_s - printed_at >= 1.0)) {
      printed_best = s.best;
      printed_at = s.elapsed_s;
      if (s.best >= 0)
        fmt::print(stderr, "iteration {:6d}  best = {:.6g}  ({:.2f} s)\n", s.iteration, s.best, s.elapsed_s);
      else
        fmt::print(stderr, "iteration {:6d}  no plan within the battery limits yet  ({:.2f} s)\n", s.iteration, s.elapsed_s);
    }
    if (outs.enabled(frames_id) && s.rings)
      outs.write_to_directory(frames_id, fmt::format("epoch_{:03d}.png", s.iteration),
                              viz::render_picture(frame_scene(pr, pb, so.solver, s), viz::ImageFormat::Png, so.width));
    if (outs.enabled(frames_id) && s.rings) frames.push_back(frame_record(pr, s));
  };
  const Plan p = plan_with_flags(pr, rq);
  if (outs.enabled(frames_id)) outs.write_to_directory(frames_id, "frames.json", viz::frames_json_text(frames));
  if (!p.validation.ok() && p.feasible)
    throw std::runtime_error("solution failed validation: " + p.validation.detail);  // a bug, not bad input
  const std::string plan_text = plan_json_text(pr, p, !so.no_time);
  if (outs.enabled(out_id)) outs.set(out_id, plan_text);
  if (outs.enabled(waypoints.id)) waypoints.set(outs, problem::plan_from_json(plan_text, "plan"));
  const std::string title = fmt::format("{} {} k={}", pr.name(), so.solver, so.robots);
  if (outs.enabled(svg_id))
    outs.set(svg_id, viz::render_picture(with_base(viz::plan_scene(pr, p.solution, title), pb), viz::ImageFormat::Svg, so.width));
  if (outs.enabled(png_id))
    outs.set(png_id, viz::render_picture(with_base(viz::plan_scene(pr, p.solution, title), pb), viz::ImageFormat::Png, so.width));
  outs.commit();
  if (!so.quiet) {
    // Four decimals, or 5 significant digits for the lengths of maps smaller than that.
    auto len = [](double x) { return x == 0 || std::abs(x) >= 0.1 ? fmt::format("{:.4f}", x) : fmt::format("{:.4e}", x); };
    fmt::print(report, "{} {} k={} n={} seed={}: L = {}  CE = {}  CQ = {:.4f}  lower bound = {}\n", pr.name(), so.solver,
               so.robots, pr.goal_count(), so.seed, len(p.max_length), len(p.total_length), p.cq, len(p.lower_bound));
    fmt::print(report, "  {} iterations ({}), time {:.3f} s after {:.3f} s preprocessing\n", p.iterations,
               solvers::status_name(p.status), p.time_s, pr.preprocessing_seconds());
    if (pr.fleet_is_special())
      fmt::print(report, "  longest route time {:.4f} s (lower bound {:.4f} s)\n", p.max_time, p.lower_bound);
  }
  if (!p.feasible) {
    // The plan is written (with "feasible": false); exit 3 says no route within the limits was found.
    fmt::print(stderr, "polymtsp: error: {}\n", problem::over_limit_message(pr, p.solution, p.fleet, pb.unit));
    return kExitInfeasible;
  }
  return 0;
}

int cmd_solvers(bool json) {
  if (json) {
    std::cout << solvers::registry_json().dump(1) << "\n";
    return 0;
  }
  for (const auto& s : solvers::registry()) {
    fmt::print("{}\n  {}\n", s.name, s.description);
    for (const auto& p : s.params) {
      const std::string range = p.type == solvers::ParamType::Choice ? fmt::format("{}", fmt::join(p.choices, " | "))
                                                                     : fmt::format("[{}, {}]", p.min, p.max);
      fmt::print("  {:<16} default {}, {}{}\n      {}\n", flag_of(p.key), p.default_value.dump(), range,
                 p.unit.empty() ? "" : fmt::format(" ({})", p.unit), p.help);
    }
  }
  return 0;
}

// --starts, --ends, --max-length, --speeds, --fleet (docs/FLEET.md).
void add_fleet_flags(CLI::App* solve, SolveOptions& so) {
  solve->add_option("--starts", so.fleet_lists.starts,
                    "robot starts \"x,y;x,y;...\" in map units, one per robot (default: all at the depot)");
  solve->add_option("--ends", so.fleet_lists.ends,
                    "start (closed tours, default), open (routes end at their last goal) or \"x,y;...\" one end per robot");
  add_real(solve, "--max-length", so.fleet_lists.max_length, RealRange::Positive,
           "battery limit on every robot's route length, world units (exit 3 when no plan within it is found)");
  solve->add_option("--speeds", so.fleet_lists.speeds,
                    "robot speeds \"v;v;...\" in world units per second, one per robot (default 1; the objective is the "
                    "longest route time)");
  solve->add_option("--fleet", so.fleet_file, "fleet.json: every robot's name, start, end, max_length and speed (docs/FLEET.md)");
}

// One flag per parameter key of any registered solver; its help lists each solver's default.
void add_solver_flags(CLI::App* solve, SolveOptions& so) {
  std::set<std::string> keys;
  for (const auto& s : solvers::registry())
    for (const auto& p : s.params) keys.insert(p.key);
  for (const auto& key : keys) {
    std::string help, type;
    std::vector<std::string> defaults;
    for (const auto& s : solvers::registry())
      if (const auto* p = solvers::find_param(s, key)) {
        if (help.empty()) {
          help = p->help;
          type = p->type == solvers::ParamType::Integer ? "INT"
                 : p->type == solvers::ParamType::Real  ? "NUMBER"
                                                        : fmt::format("{}", fmt::join(p->choices, "|"));
        }
        defaults.push_back(fmt::format(
            "{} {}", s.name, p->default_value.is_string() ? p->default_value.get<std::string>() : p->default_value.dump()));
      }
    solve
        ->add_option_function<std::string>(
            flag_of(key), [&so, key](const std::string& text) { so.solver_flags[key] = text; },
            fmt::format("{} (default: {})", help, fmt::join(defaults, ", ")))
        ->type_name(type);
  }
}

}  // namespace

void add_solve_commands(CLI::App& app, Commands& cmds) {
  auto so = std::make_shared<SolveOptions>();
  auto* solve = app.add_subcommand("solve", "plan k closed collision-free routes minimising the longest");
  solve->add_option("PROBLEM", so->path, "map with cities, or instance file")->required();
  add_integer(solve, "--robots,-k", so->robots, 1, kIntMax,
              "number of robots k (>= 1; with a fleet, default: its size; --starts: robots beyond its points start at the "
              "depot)");
  add_fleet_flags(solve, *so);
  solve->add_option("--solver", so->solver, fmt::format("one of: {} (see polymtsp solvers)", solvers::solver_names()))
      ->capture_default_str();
  add_solver_flags(solve, *so);
  solve->add_option(
      "--depot", so->co.depot,
      "center (maps' default; on instances the cities' centroid), X,Y in map units, or city:I (instances' default: city:0)");
  add_integer(solve, "--seed", so->seed, uint64_t{0}, kSeedMax, "random seed (same seed, same plan)")->default_str("1");
  add_real(solve, "--time-limit", so->time_limit, RealRange::Positive,
           "wall-clock limit in seconds for solving, after preprocessing (default: none; the solver's own stopping rule)");
  solve->add_option("--out", so->out, "write plan.json ('-': standard output)");
  solve->add_option("--svg", so->svg, "write the plan as SVG ('-': standard output)");
  solve->add_option("--png", so->png, "write the plan as PNG ('-': standard output)");
  solve->add_option("--waypoints", so->waypoints, "write waypoints by extension: .csv, .yaml (nav2) or .geojson");
  solve->add_option("--frames", so->frames,
                    "write one PNG per epoch and frames.json (the rings per epoch, for view --frames) into this directory (paper "
                    "Fig. 5; SOM solvers)");
  add_integer(solve, "--width", so->width, 100, 8000, "picture width in pixels")->default_str("1000");
  solve->add_flag("--no-time", so->no_time, "write time_s as null, so plan.json is byte-identical across runs");
  solve->add_flag("--progress", so->progress, "print preprocessing steps and every epoch on stderr");
  solve->add_flag("--quiet,-q", so->quiet, "print nothing on success");
  solve->add_flag("--labels", so->labels, "number each goal by its visit order in its tour (--svg, --png)");
  add_common(solve, so->co, true);
  cmds.push_back({solve, [so] { return cmd_solve(*so); }});

  auto json = std::make_shared<bool>(false);
  auto* list = app.add_subcommand("solvers", "the solvers, their parameters, defaults and limits");
  list->add_flag("--json", *json, "as JSON (name, description, params: key, type, min, max, default, unit, help)");
  cmds.push_back({list, [json] { return cmd_solvers(*json); }});
}

}  // namespace polymtsp::cli
