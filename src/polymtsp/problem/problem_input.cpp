#include "polymtsp/problem/problem_input.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp::problem {

std::string scale_rule(double scale) {
  return fmt::format("must be in [{:g}, {:g}] (world units per map unit), got {}", kMinScale, kMaxScale, scale);
}

std::string city_name(const ProblemInput& in, size_t i) {
  return in.source.empty() ? fmt::format("cities[{}]", i) : fmt::format("city {}", i);
}

namespace {

// Replaces every whole occurrence of `from` in s by `to`.
void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

// Domain's ring names (geometry::ring_name: "obstacle i", 1-based) as the fields of an in-memory
// input (holes[i - 1]). From the highest number down, so "obstacle 1" never matches inside an
// "obstacle 12" that is still to be renamed.
std::string name_fields(std::string message, size_t holes) {
  for (size_t i = holes; i >= 1; --i)
    replace_all(message, geometry::ring_name(static_cast<int>(i)), fmt::format("holes[{}]", i - 1));
  return message;
}

}  // namespace

geometry::Domain map_domain(const ProblemInput& in) {
  try {
    return geometry::Domain(in.border, in.holes, in.scale);
  } catch (const InputError& e) {
    if (in.source.empty()) throw InputError(name_fields(e.what(), in.holes.size()));
    throw InputError(in.source + ": " + e.what());
  }
}

FreeSpace free_space(const ProblemInput& in, double robot_radius) {
  if (!in.has_map) throw std::invalid_argument("free_space: the input has no map");
  geometry::Domain map = map_domain(in);
  std::vector<geometry::Domain> components = map.inflated(robot_radius / in.scale);
  return FreeSpace{std::move(map), std::move(components)};
}

}  // namespace polymtsp::problem
