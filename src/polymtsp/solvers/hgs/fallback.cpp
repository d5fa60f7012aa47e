#include "polymtsp/solvers/hgs/fallback.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "polymtsp/geometry/point.hpp"

namespace polymtsp::solvers::hgs {

// The classic iterative conversion: per level, the quadrant gives two bits of the index and the
// square is rotated/reflected so that the curve inside the quadrant has the standard orientation.
uint64_t hilbert_index(uint32_t x, uint32_t y) {
  constexpr uint32_t kSide = 1u << 16;
  uint64_t d = 0;
  for (uint32_t s = kSide / 2; s > 0; s /= 2) {
    const uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = kSide - 1 - x;
        y = kSide - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

std::vector<int> hilbert_order(const paths::Oracle& oracle, int goals) {
  double x0 = INFINITY, y0 = INFINITY, side = 0;
  for (int g = 1; g <= goals; ++g) x0 = std::min(x0, oracle.city(g).x), y0 = std::min(y0, oracle.city(g).y);
  for (int g = 1; g <= goals; ++g) side = std::max({side, oracle.city(g).x - x0, oracle.city(g).y - y0});
  const double cell = side > 0 ? 65535.0 / side : 0.0;
  std::vector<std::pair<uint64_t, int>> key;
  key.reserve(static_cast<size_t>(goals));
  for (int g = 1; g <= goals; ++g) {
    const auto gx = static_cast<uint32_t>((oracle.city(g).x - x0) * cell),
               gy = static_cast<uint32_t>((oracle.city(g).y - y0) * cell);
    key.emplace_back(hilbert_index(gx, gy), g);
  }
  std::sort(key.begin(), key.end());
  std::vector<int> order;
  order.reserve(key.size());
  for (const auto& [k, g] : key) order.push_back(g);
  return order;
}

std::vector<std::vector<int>> space_filling_runs(const paths::Oracle& oracle, int goals, int robots) {
  const std::vector<int> order = hilbert_order(oracle, goals);
  // step[i]: straight-line length from the previous goal of the order (the depot for the first).
  std::vector<double> step(order.size());
  double total = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    const geometry::Point a = oracle.city(i == 0 ? 0 : order[i - 1]), b = oracle.city(order[i]);
    step[i] = geometry::distance(a, b);
    total += step[i];
  }
  std::vector<std::vector<int>> runs(static_cast<size_t>(robots));
  double walked = 0;
  size_t r = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    walked += step[i];
    // Robot r takes the goals up to its share (r + 1) / robots of the total length.
    if (r + 1 < runs.size() && !runs[r].empty() && walked > total * static_cast<double>(r + 1) / robots) ++r;
    runs[r].push_back(order[i]);
  }
  return runs;
}

}  // namespace polymtsp::solvers::hgs
