#pragma once
// The interactive plan viewer (`polymtsp view`, issue 17): one self-contained HTML file (inline
// SVG drawn by inline JavaScript; no network, no CDN) showing a plan.json over its map. Per
// robot: the route in its colour (viz::robot_colour, as in the PNG pictures) with direction
// arrows and numbered goals, a legend entry with its length (and time, when the plan has one per
// tour) and a toggle; the depot and per-robot starts; a scale bar in world units; hovering a goal
// names robot, visit order and input index; a play button and a time slider move each robot
// along its path at its speed (length / time when the tour has a time, else 1 world unit per
// second). With a SOM run's epochs (solve --frames DIR writes DIR/frames.json) an epoch slider
// draws each robot's ring of the chosen epoch (paper Fig. 5). The page writes a self-check into the DOM (#polymtsp-selfcheck)
// that browser tests read.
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

/// One observed epoch of a SOM run (paper Fig. 5): the rings' nodes per robot, in the plan's
/// coordinates (map units; the map file's own frame, as plan.json's).
struct Frame {
  int epoch = 0;                                    ///< the solver's epoch number (>= 0)
  double gain = 0;                                  ///< gain G of the epoch (finite)
  double error = 0;                                 ///< the epoch's error (world units, finite)
  std::vector<std::vector<geometry::Point>> rings;  ///< one ring per robot, its nodes in ring order
};

/// The epochs of a run and the file they came from (named in messages).
struct Frames {
  std::string source;
  std::vector<Frame> epochs;
};

/// frames.json (docs/PLAN_FORMAT.md, "frames.json"): {"format": "polymtsp-frames", "version": 1,
/// "epochs": [{"epoch", "gain", "error", "rings": [[[x, y], ...] per robot]}, ...]}.
std::string frames_json_text(const std::vector<Frame>& epochs);

/// Reads frames.json; throws InputError naming `source` and the field
/// ("frames.json: epochs[2].gain must be a finite number, got \"x\"").
Frames frames_from_json(const std::string& text, const std::string& source);

/// The viewer page of `plan` (a plan.json document, checked by problem::plan_from_json; `source`
/// names it in messages) over `map` (may be null: the routes alone). Optional per-tour fields
/// of fleet plans are shown when present: `time` (seconds, finite >= 0), `robot` (a name or
/// number), `start` and `end` ([x, y], map units); plan `max_time`. Throws InputError naming the
/// field ("plan.json: tours[1].time must be a finite number >= 0, got ...") when one is malformed.
/// `frames` (may be null) adds the epoch slider; every epoch must have one ring per tour (else
/// InputError naming frames.source and the epoch).
std::string plan_viewer_html(const nlohmann::json& plan, const std::string& source, const ViewerMap* map,
                             const std::string& title, const Frames* frames = nullptr);

}  // namespace polymtsp::viz
