#include "polymtsp/io/load_problem.hpp"

namespace polymtsp::io {

problem::ProblemInput problem_input(MapFile file) {
  problem::ProblemInput in;
  in.name = std::move(file.name);
  in.source = std::move(file.source);
  in.sha256 = std::move(file.sha256);
  in.has_map = file.has_map;
  in.origin = file.origin;
  in.border = std::move(file.border);
  in.holes = std::move(file.holes);
  in.cities = std::move(file.cities);
  in.scale = file.scale;
  in.world_unit = std::move(file.world_unit);
  in.robot_radius = file.robot_radius;
  in.metric = file.metric;
  return in;
}

void replace_cities(MapFile& file, const std::string& cities_path) {
  file.cities = read_cities_file(cities_path);
  if (file.has_map) {
    for (geometry::Point& c : file.cities) c = c - file.origin;  // into the map's frame (exact for points of its box)
  } else {
    file.origin = {};  // the cities are the whole instance: their own frame
    to_local_frame(file);
  }
}

problem::Problem problem_from_file(MapFile file, const problem::ProblemOptions& opt,
                                   const std::optional<std::string>& cities_file) {
  if (cities_file) replace_cities(file, *cities_file);
  return problem::Problem::from_input(problem_input(std::move(file)), opt);
}

problem::Problem load_problem(const std::string& path, const problem::ProblemOptions& opt,
                              const std::optional<std::string>& cities_file) {
  return problem_from_file(read_map_file(path), opt, cities_file);
}

}  // namespace polymtsp::io
