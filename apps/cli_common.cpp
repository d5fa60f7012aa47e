#include "cli_common.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>

#include "polymtsp/io/load_problem.hpp"

namespace polymtsp::cli {

void print_warnings(const io::MapFile& f) {
  for (const auto& w : f.warnings) fmt::print(stderr, "polymtsp: warning: {}\n", w);
}

problem::ProblemOptions CommonOptions::to_problem() const {
  problem::ProblemOptions o;
  o.robot_radius = radius;
  o.scale = scale;
  o.threads = threads;
  if (!depot.empty()) problem::parse_depot(depot, o);
  return o;
}

grid::GridOptions CommonOptions::grid_options() const {
  grid::GridOptions g = grid;
  problem::ProblemOptions o;
  if (!depot.empty()) problem::parse_depot(depot, o);
  if (o.depot == problem::DepotRule::Point) g.depot = o.depot_point;  // keep the depot's free component
  return g;
}

io::MapFile read_map(const std::string& path, const CommonOptions& co) {
  io::MapFile f = io::read_map_file(path, co.grid_options());
  if (f.format != io::FileFormat::RosGrid && co.grid.any_set())
    throw InputError(
        fmt::format("--unknown, --simplify and --min-obstacle-area apply to ROS map_server maps (.yaml) only, not to "
                    "{} ({})",
                    path, io::format_name(f.format)));
  return f;
}

LoadedMap load_map(const std::string& path, const CommonOptions& co) {
  const std::optional<double> radius_opt = co.radius, scale = co.scale;
  LoadedMap m;
  m.file = read_map(path, co);
  m.robot_radius = radius_opt.value_or(m.file.robot_radius);
  print_warnings(m.file);
  if (scale) m.file.scale = *scale;  // --scale is checked when parsed
  if (!m.file.has_map) return m;
  auto comps = problem::free_space(io::problem_input(m.file), m.robot_radius).components;
  m.components = static_cast<int>(comps.size());
  m.env = std::make_unique<mesh::Environment>(std::move(comps.front()));
  m.other_components.assign(std::make_move_iterator(comps.begin() + 1), std::make_move_iterator(comps.end()));
  return m;
}

std::optional<grid::GridMap> picture_grid(const std::string& path, const io::MapFile& f, const CommonOptions& co) {
  if (f.format != io::FileFormat::RosGrid) return std::nullopt;
  return grid::import_grid_map(io::read_text_file(path), path, co.grid_options());
}

namespace {
struct ProcessUsage {
  double cpu_seconds;  // user + system CPU seconds so far, every thread
  double peak_rss_mb;  // peak resident memory so far
};

// One getrusage call for both figures of a stage's last line.
ProcessUsage process_usage() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  auto secs = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return {secs(ru.ru_utime) + secs(ru.ru_stime), static_cast<double>(ru.ru_maxrss) / 1024.0};
}
}  // namespace

// Preprocessing progress on stderr. On a terminal: one updating line per stage, shown once a
// stage has run for a second (small maps stay silent). Otherwise, with --progress (verbose):
// a line per 10 % step (one line for the one-step stages). Silent when neither.
paths::ProgressFn preprocess_progress(bool verbose) {
  const bool tty = isatty(2) != 0;
  if (!tty && !verbose) return {};
  struct State {
    std::chrono::steady_clock::time_point t0;
    double cpu0 = 0;  // process CPU seconds (all threads) at the stage's start
    int stage = -1;   // stage of the last call
    bool shown = false;
    int decile = -1;  // last 10 % step printed (non-terminal)
  };
  auto st = std::make_shared<State>();
  return [st, tty, verbose](paths::PreprocessStage stage, int done, int total) {
    const auto now = std::chrono::steady_clock::now();
    if (static_cast<int>(stage) != st->stage) {  // a new stage starts its own clock
      st->stage = static_cast<int>(stage);
      st->t0 = now;
      st->cpu0 = process_usage().cpu_seconds;
      st->shown = false;
      st->decile = -1;
    }
    const double secs = std::chrono::duration<double>(now - st->t0).count();
    const char* name = paths::stage_name(stage);
    const int pct = total > 0 ? static_cast<int>(100LL * done / total) : 100;
    // A stage's last line also gives its CPU seconds (all threads) and the process's peak
    // resident memory so far.
    auto line = [&] {
      std::string peak;
      if (done == total) {
        const ProcessUsage u = process_usage();
        peak = fmt::format(", {:.1f} s CPU, peak RSS {:.0f} MB", u.cpu_seconds - st->cpu0, u.peak_rss_mb);
      }
      return fmt::format("preprocessing: {} {:3d} % ({}/{}, {:.1f} s{})", name, pct, done, total, secs, peak);
    };
    if (tty) {
      if (!st->shown && secs < 1.0) return;
      st->shown = true;
      fmt::print(stderr, "\r{}{}", line(), done == total ? "\n" : "");
    } else if (verbose && pct / 10 != st->decile && (total > 1 || done == total)) {  // one-step stages: their end
      st->decile = pct / 10;
      fmt::print(stderr, "{}\n", line());
    }
  };
}

void add_grid_options(CLI::App* c, grid::GridOptions& g) {
  c->add_option_function<std::string>(
       "--unknown",
       [&g](const std::string& s) {
         if (s != "free" && s != "obstacle") throw InputError(fmt::format("--unknown must be free or obstacle, got {}", s));
         g.unknown_free = s == "free";
       },
       "map_server maps: unknown cells are obstacle (default) or free")
      ->type_name("free|obstacle");
  add_real(c, "--simplify", g.simplify, RealRange::NonNegative,
           "map_server maps: simplification tolerance in metres, inward only (default one pixel; 0 keeps every pixel corner)");
  add_real(c, "--min-obstacle-area", g.min_obstacle_area, RealRange::NonNegative,
           "map_server maps: obstacle specks below this area (m^2) are removed (default 4 pixels' area)");
}

void add_common(CLI::App* c, CommonOptions& co, bool problem_opts) {
  add_real(c, "--robot-radius", co.radius, RealRange::NonNegative,
           "robot radius in world units; obstacles are inflated by it (>= 0; default: the file's ROBOT_RADIUS, else 0)");
  add_real(c, "--scale", co.scale, RealRange::Positive, "world units per map unit (default: the file's [SCALE], else 1)");
  add_grid_options(c, co.grid);
  if (problem_opts) {
    c->add_option("--cities", co.cities, "read the cities from this file (x y or id x y lines)");
    add_integer(c, "--threads", co.threads, 0, kMaxThreads, "preprocessing threads (0 = all cores)")->default_str("0");
  }
}

}  // namespace polymtsp::cli
