#pragma once
// Shared set-up for the micro benchmarks: shared-data maps and seeded random cities in W.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/io/map_file.hpp"

namespace polymtsp::bench {

// Peak resident set of this process in MB since the last reset_peak_rss() (Linux VmHWM). The
// benchmarks share one process, so each resets the peak first (clear_refs 5, Linux >= 4.0);
// peak_rss_mb() returns -1 where /proc does not offer it or the reset failed (the peak would be
// the process's).
inline bool& peak_reset_ok() {
  static bool ok = false;
  return ok;
}
inline void reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  peak_reset_ok() = static_cast<bool>(out);
}
inline double peak_rss_mb() {
  if (!peak_reset_ok()) return -1;
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return -1;
}

inline std::string data_file(const std::string& rel) {
  const char* env = std::getenv("POLYMTSP_DATA_DIR");
  return std::string(env ? env : POLYMTSP_DATA_DIR) + "/" + rel;
}

inline geometry::Domain load_domain(const std::string& rel) {
  const io::MapFile m = io::read_map_file(data_file(rel));
  return geometry::Domain(m.border, m.holes, m.scale);
}

inline std::vector<geometry::Point> random_cities(const geometry::Domain& d, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(d.min_x(), d.max_x()), uy(d.min_y(), d.max_y());
  std::vector<geometry::Point> out;
  while (static_cast<int>(out.size()) < n) {
    const geometry::Point p{ux(rng), uy(rng)};
    if (d.locate(p) == geometry::PointLocation::Inside) out.push_back(p);
  }
  return out;
}

/// The stress-map family of scripts/make_large_map.py (issue 16 item 3), built in memory: a
/// square border around a g x g grid of star-shaped holes with v vertices each (radius 0.2-0.4
/// around each cell centre, so every grid corner is free), g * g * v + 4 vertices in all.
/// Same shape as the script's maps, not the same random numbers.
inline geometry::Domain star_grid_domain(int g, int v, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double two_pi = 6.283185307179586;
  geometry::Ring border = {{-1.0, -1.0}, {g + 1.0, -1.0}, {g + 1.0, g + 1.0}, {-1.0, g + 1.0}};
  std::vector<geometry::Ring> holes;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      const double base = u(rng) * two_pi;
      geometry::Ring h;
      for (int q = 0; q < v; ++q) {
        const double a = base + two_pi * q / v, r = 0.2 + 0.2 * u(rng);
        h.push_back({i + 0.5 + r * std::cos(a), j + 0.5 + r * std::sin(a)});
      }
      holes.push_back(std::move(h));
    }
  return geometry::Domain(std::move(border), std::move(holes));
}

/// n distinct grid corners of star_grid_domain(g, ...) (all free), in seeded random order.
inline std::vector<geometry::Point> grid_corner_cities(int g, int n, uint64_t seed) {
  std::vector<geometry::Point> corners;
  for (int i = 0; i <= g; ++i)
    for (int j = 0; j <= g; ++j) corners.push_back({static_cast<double>(i), static_cast<double>(j)});
  std::shuffle(corners.begin(), corners.end(), std::mt19937_64(seed));
  corners.resize(std::min(corners.size(), static_cast<size_t>(n)));
  return corners;
}

}  // namespace polymtsp::bench
