#pragma once
// The interactive plan viewer (`polymtsp view`, issue 17): one self-contained HTML file (inline
// SVG drawn by inline JavaScript; no network, no CDN) showing a plan.json over its map. Per
// robot: the route in its colour (viz::robot_colour, as in the PNG pictures) with direction
// arrows and numbered goals, a legend entry with its length (and time, when the plan has one per
// tour) and a toggle; the depot and per-robot starts; a scale bar in world units; hovering a goal
// names robot, visit order and input index; a play button and a time slider move each robot
// along its path at its speed (length / time when the tour has a time, else 1 world unit per
// second). The page writes a self-check into the DOM (#polymtsp-selfcheck) that browser tests read.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "polymtsp/geometry/point.hpp"
#include "polymtsp/grid/grid_map.hpp"

namespace polymtsp::viz {

/// The map under a plan, in the map file's own coordinates (map units; MapFile coordinates plus
/// its origin), as the plan's coordinates are.
struct ViewerMap {
  geometry::Ring border;                ///< outer ring of the free space (may be empty: a Euclidean instance)
  std::vector<geometry::Ring> holes;    ///< obstacles
  std::vector<geometry::Point> cities;  ///< input cities: goals of version-1 plans (which do not carry them)
  const grid::GridMap* grid = nullptr;  ///< ROS map_server map: its occupancy grid drawn under the polygon
};

/// The viewer page of `plan` (a plan.json document, checked by problem::plan_from_json; `source`
/// names it in messages) over `map` (may be null: the routes alone). Optional per-tour fields
/// of fleet plans are shown when present: `time` (seconds, finite >= 0), `robot` (a name or
/// number), `start` and `end` ([x, y], map units); plan `max_time`. Throws InputError naming the
/// field ("plan.json: tours[1].time must be a finite number >= 0, got ...") when one is malformed.
std::string plan_viewer_html(const nlohmann::json& plan, const std::string& source, const ViewerMap* map,
                             const std::string& title);

}  // namespace polymtsp::viz
