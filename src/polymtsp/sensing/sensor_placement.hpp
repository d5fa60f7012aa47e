#pragma once
// Sensing locations that together see all of W within a visibility range (paper §2, §6,
// Table 2): every point of W must be joined to some location by a segment inside W of length
// at most the range. Method: greedy set cover of a fine sample of W by candidate locations,
// then redundancy elimination (details in sensor_placement.cpp). After robot-radius inflation W
// may fall apart into several components (geometry::Domain::inflated); placement and check take
// them all, so no component is left out silently.
#include <cstdint>
#include <vector>

#include "polymtsp/mesh/environment.hpp"

namespace polymtsp::sensing {

using geometry::Point;

/// The free space W as its connected components, e.g. one Environment per domain of
/// geometry::Domain::inflated (largest first). Non-owning; no entry is null.
using Components = std::vector<const mesh::Environment*>;

/// Index in w of the component containing p (closed), or -1. O(components) bucket-grid locates.
int component_of(const Components& w, Point p);

/// Makes every location one that a problem file holds exactly. A file stores location + origin
/// (the local frame's origin, io::to_local_frame), read back as (x + origin) - origin: with a
/// non-zero origin a location on the boundary of W can round to a point outside it, and the
/// written problem would be refused. Such a location moves to the nearest point of the file's
/// coordinate grid (the doubles at x + origin) within 2 grid steps that lies in the same
/// component; otherwise it is rounded. Every location is left rounded; origin (0, 0) changes nothing.
void make_representable(const Components& w, std::vector<Point>& locations, Point origin);

/// A point inside the component: the vertex average of its largest convex cell (inside the cell
/// because the cell is convex).
Point interior_point(const mesh::Environment& env);

struct PlacementParams {
  double range = 1.0;                  ///< visibility range d, map units (> 0, finite)
  double target_spacing = 1.0 / 12;    ///< spacing of the coverage sample, fraction of d (0, 0.5]
  double candidate_spacing = 1.0 / 6;  ///< spacing of the candidate grid, fraction of d (0, 1]
  int random_candidates = 4000;        ///< extra uniformly random candidates (seeded), >= 0
  uint64_t seed = 1;                   ///< seed for the random candidates
};

struct PlacementResult {
  std::vector<Point> locations;  ///< sensing locations in W (map units)
  int targets = 0;               ///< coverage sample size
  int candidates = 0;            ///< candidate locations considered
  int removed_redundant = 0;     ///< locations dropped by redundancy elimination
  int swaps = 0;                 ///< 2-for-1 replacements made by the local search
  int refinement_added = 0;      ///< locations added by adaptive refinement of shadowed parts
};

/// What location p sees of its component (for pictures, paper §2's visibility within range):
/// convex pieces, each a partition cell cut by the view cone through which p sees into it
/// (counter-clockwise, map units), from the cone expansion of paths::VisibilityExpander limited to
/// `range` (map units, > 0). Only cells within range are reached, but the pieces are NOT clipped
/// to the range disc: callers intersect with it (a picture clips to the disc). Pieces may share
/// edges and, where p lies on a cell boundary, overlap. Empty when p is outside env.
/// Cost: the cells the range-limited expansion reaches (not the whole map).
std::vector<std::vector<Point>> visible_region(const mesh::Environment& env, Point p, double range);

/// visible_region of every location in the component of w holding it (empty for a location
/// outside W), sharing one expander per component.
std::vector<std::vector<std::vector<Point>>> visible_regions(const Components& w, const std::vector<Point>& locations,
                                                             double range);

/// Throws InputError for a bad range or parameters. Deterministic for a given seed.
/// Complexity: O(candidates x cells within range) visibility expansions + greedy O(pairs log).
/// Never returns an empty set of locations.
PlacementResult place_sensors(const mesh::Environment& env, const PlacementParams& params);

/// place_sensors in every component of w, one result per component in the order of w (each with
/// the same parameters and seed, so a component's locations do not depend on the others).
std::vector<PlacementResult> place_sensors(const Components& w, const PlacementParams& params);

struct ComponentCoverage {
  int locations = 0;  ///< locations inside this component
  int samples = 0;    ///< test points in this component
  int uncovered = 0;  ///< of those, seen by no location within range
};

struct CoverageReport {
  int samples = 0;    ///< random points of W tested
  int uncovered = 0;  ///< of those, seen by no location within range
  double uncovered_fraction() const { return samples ? static_cast<double>(uncovered) / samples : 0.0; }
  std::vector<Point> uncovered_points;        ///< up to 1000 of them, for pictures
  std::vector<ComponentCoverage> components;  ///< one per component of W, in the order given
};

/// Most random points of one check, [1, kMaxCheckSamples]: about 11 s of work on this project's
/// VM (1e7 take 2.3 s on the warehouse map), the same order as placement's sample limit.
inline constexpr int kMaxCheckSamples = 50'000'000;

/// Independent check over all of W: `samples` uniformly random points of the union of the
/// components (own seed), each tested by a segment walk against the locations of its component
/// within range. A component too small to receive a random point is tested at its
/// interior_point (one extra sample), so an uncovered component always shows as uncovered.
/// Throws InputError for a location outside every component. O(samples x (components +
/// locations nearby x walk)).
CoverageReport check_coverage(const Components& w, const std::vector<Point>& locations, double range, int samples, uint64_t seed);

/// The same for a single component.
CoverageReport check_coverage(const mesh::Environment& env, const std::vector<Point>& locations, double range, int samples,
                              uint64_t seed);

}  // namespace polymtsp::sensing
