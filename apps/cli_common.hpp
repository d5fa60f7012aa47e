#pragma once
// What every command of the polymtsp CLI shares: strict numeric options, the map/problem options,
// warnings and progress on stderr, and how a command group registers its subcommands.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/grid/grid_map.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/io/output_file.hpp"
#include "polymtsp/mesh/environment.hpp"
#include "polymtsp/paths/geodesic_oracle.hpp"
#include "polymtsp/problem/problem.hpp"

namespace polymtsp::cli {

using geometry::Point;

/// A subcommand and what runs when it is chosen (after the whole command line has parsed).
struct Command {
  CLI::App* sub = nullptr;
  std::function<int()> run;
};
using Commands = std::vector<Command>;

// Numeric options are parsed here, not by CLI11: CLI11 2.1 reads "010" as octal 8, wraps
// "--seed -1" to 2^64 - 1, saturates larger values and states ranges as 309-digit numbers. Plain
// decimal only (std::from_chars: no sign '+', no spaces, no hex), the allowed range in the message.
template <class T>
T parse_integer_option(const std::string& name, const std::string& text, T lo, T hi) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
    throw InputError(fmt::format("{} must be an integer in [{}, {}], got {}", name, lo, hi, text));
  return v;
}

enum class RealRange { Positive, NonNegative };

inline double parse_real_option(const std::string& name, const std::string& text, RealRange range) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  const bool ok = ec == std::errc() && end == text.data() + text.size() && std::isfinite(v) &&
                  (range == RealRange::Positive ? v > 0 : v >= 0);
  if (!ok)
    throw InputError(range == RealRange::Positive ? fmt::format("{} must be a positive number, got {}", name, text)
                                                  : fmt::format("{} must be a finite number >= 0, got {}", name, text));
  return v;
}

// The long name of "--robots,-k" (what messages call the option).
inline std::string option_name(const std::string& flags) { return flags.substr(0, flags.find(',')); }

// Binds an integer option (plain T or std::optional<T>) to parse_integer_option; the callback
// throws InputError during app.parse().
template <class Target, class T>
CLI::Option* add_integer(CLI::App* c, const std::string& flags, Target& target, T lo, T hi, const std::string& desc) {
  return c
      ->add_option_function<std::string>(
          flags,
          [&target, name = option_name(flags), lo, hi](const std::string& s) {
            target = parse_integer_option<T>(name, s, lo, hi);
          },
          desc)
      ->type_name(std::is_signed_v<T> ? "INT" : "UINT");
}

template <class Target>
CLI::Option* add_real(CLI::App* c, const std::string& flags, Target& target, RealRange range, const std::string& desc) {
  return c
      ->add_option_function<std::string>(
          flags,
          [&target, name = option_name(flags), range](const std::string& s) { target = parse_real_option(name, s, range); }, desc)
      ->type_name("NUMBER");
}

constexpr int kIntMax = std::numeric_limits<int>::max();
// Exit status of `solve` when the plan it wrote is infeasible (a route over its robot's
// max_length, issue 14); 2 is bad input, 3 also out of memory, 4 an internal error.
constexpr int kExitInfeasible = 3;
constexpr uint64_t kSeedMax = std::numeric_limits<uint64_t>::max();
// More preprocessing threads than this only add overhead on any machine we know of; refusing
// them avoids a std::system_error (an "internal error") when the OS runs out of threads.
constexpr int kMaxThreads = 1024;

// Where human-readable reports go: stderr when an output is standard output ("-").
inline std::FILE* report_stream(const io::Outputs& outs) { return outs.uses_stdout() ? stderr : stdout; }

void print_warnings(const io::MapFile& f);

struct CommonOptions {
  std::optional<double> radius;
  std::optional<double> scale;
  std::string depot;
  std::optional<std::string> cities;
  int threads = 0;
  grid::GridOptions grid;  ///< ROS map_server maps: --unknown, --simplify, --min-obstacle-area (--depot X,Y below)
  problem::ProblemOptions to_problem() const;
  /// The grid options with --depot X,Y as the point whose free component is kept.
  grid::GridOptions grid_options() const;
};

/// Any MAP: a ROS map_server map gets the grid options, which no other format takes.
io::MapFile read_map(const std::string& path, const CommonOptions& co);

struct LoadedMap {
  io::MapFile file;
  double robot_radius = 0;  ///< world units
  int components = 0;
  std::unique_ptr<mesh::Environment> env;          ///< the largest free-space component
  std::vector<geometry::Domain> other_components;  ///< the others, largest first (sense covers them too)
};

LoadedMap load_map(const std::string& path, const CommonOptions& co);

/// For pictures: the occupancy grid of a ROS map_server map (imported again with the same
/// options, about as long as reading the map), nothing for other formats.
std::optional<grid::GridMap> picture_grid(const std::string& path, const io::MapFile& f, const CommonOptions& co);

/// The world unit a picture's scale bar names: the map's ("m" for ROS maps, UNITS=), else "units".
inline std::string world_unit(const io::MapFile& f) { return f.world_unit.empty() ? "units" : f.world_unit; }

/// Preprocessing progress on stderr (see cli_common.cpp); empty when silent.
paths::ProgressFn preprocess_progress(bool verbose);

/// --unknown, --simplify, --min-obstacle-area (ROS map_server maps).
void add_grid_options(CLI::App* c, grid::GridOptions& g);

/// --robot-radius, --scale and the grid options; with `problem_opts` also --cities and --threads.
void add_common(CLI::App* c, CommonOptions& co, bool problem_opts);

}  // namespace polymtsp::cli
