#include "cmd_export.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/map_file.hpp"

namespace polymtsp::cli {

WaypointsOutput::WaypointsOutput(io::Outputs& outs, const std::string& path) {
  if (!path.empty()) {
    const auto f = exporter::waypoint_format_of(path);
    if (!f) {
      const std::string ext = std::filesystem::path(path).extension().string();
      throw InputError(fmt::format("--waypoints {}: unknown waypoint format ({}; expected {})", path,
                                   ext.empty() ? "no extension" : "extension '" + ext + "'", exporter::waypoint_extensions()));
    }
    format = *f;
  }
  id = outs.add_file("--waypoints", path);
}

void WaypointsOutput::set(io::Outputs& outs, const problem::PlanFile& plan) const {
  if (outs.enabled(id)) outs.set(id, exporter::waypoints_text(plan, format));
}

int cmd_export(const std::string& plan_path, const std::string& waypoints) {
  if (waypoints.empty()) throw InputError("export needs --waypoints FILE");
  io::Outputs outs;
  const WaypointsOutput out(outs, waypoints);
  outs.add_input("the plan", plan_path);
  const problem::PlanFile plan = problem::plan_from_json(io::read_text_file(plan_path), plan_path);
  out.set(outs, plan);
  outs.commit();
  return 0;
}

void add_export_commands(CLI::App& app, Commands& cmds) {
  auto plan = std::make_shared<std::string>();
  auto waypoints = std::make_shared<std::string>();
  auto* exportc = app.add_subcommand("export", "waypoint file of an existing plan.json");
  exportc->add_option("PLAN", *plan, "plan.json written by solve")->required();
  exportc->add_option("--waypoints", *waypoints, "write waypoints by extension: .csv, .yaml (nav2) or .geojson");
  cmds.push_back({exportc, [=] { return cmd_export(*plan, *waypoints); }});
}

}  // namespace polymtsp::cli
