#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "polymtsp/geometry/predicates.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/mesh/environment.hpp"
#include "support/data_path.hpp"
#include "support/random_domain.hpp"

using namespace polymtsp;
using namespace polymtsp::geometry;
using namespace polymtsp::mesh;

namespace {

// Partition invariants: every cell convex and counter-clockwise; areas sum to the free area;
// every non-boundary edge is shared by exactly two cells with consistent neighbour links; every
// boundary edge of a cell is an edge of W.
void check_partition(const Domain& d, const ConvexPartition& P) {
  double area = 0;
  std::map<std::pair<int, int>, int> directed;
  for (int c = 0; c < P.cell_count(); ++c) {
    const auto& cell = P.cell(c);
    const int n = static_cast<int>(cell.vertices.size());
    ASSERT_GE(n, 3);
    for (int i = 0; i < n; ++i) {
      const Point a = P.point(cell.vertices[i]), b = P.point(cell.vertices[(i + 1) % n]), e = P.point(cell.vertices[(i + 2) % n]);
      ASSERT_NE(orientation(a, b, e), Orientation::Clockwise) << "cell " << c << " not convex";
      directed[{cell.vertices[i], cell.vertices[(i + 1) % n]}] = c;
    }
    ASSERT_GT(P.cell_area(c), 0);
    area += P.cell_area(c);
  }
  EXPECT_NEAR(area, d.area(), 1e-9 * d.area());
  for (int c = 0; c < P.cell_count(); ++c) {
    const auto& cell = P.cell(c);
    const int n = static_cast<int>(cell.vertices.size());
    for (int i = 0; i < n; ++i) {
      const int a = cell.vertices[i], b = cell.vertices[(i + 1) % n];
      auto rev = directed.find({b, a});
      if (cell.neighbors[i] < 0) {
        ASSERT_TRUE(rev == directed.end()) << "boundary edge shared";
        ASSERT_EQ(P.next_on_ring(a), b) << "cell boundary edge is not an edge of W";
      } else {
        ASSERT_TRUE(rev != directed.end());
        ASSERT_EQ(rev->second, cell.neighbors[i]);
      }
    }
  }
  // Every ring edge belongs to exactly one cell.
  for (int v = 0; v < P.vertex_count(); ++v) ASSERT_TRUE(directed.count({v, P.next_on_ring(v)})) << "ring edge missing";
}

// Naive visibility for points in general position: the open segment meets no ring edge.
bool naive_visible(const Domain& d, Point p, Point q) {
  auto ok = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i)
      if (segment_relation(p, q, r[i], r[(i + 1) % r.size()]) != SegmentRelation::Disjoint) return false;
    return true;
  };
  if (!ok(d.border())) return false;
  for (const Ring& h : d.holes())
    if (!ok(h)) return false;
  return true;
}

}  // namespace

TEST(Partition, InvariantsOnRandomDomainsBothTriangulations) {
  for (uint64_t seed = 1; seed <= 150; ++seed) {
    const Domain d = polymtsp::testing::random_domain(seed, 2 + seed % 5);
    const ConvexPartition P(d);
    check_partition(d, P);
    const TriangulationMethod flips = TriangulationMethod::DelaunayWithFlips;
    const ConvexPartition Q(d, &flips);
    EXPECT_EQ(Q.triangulation_method(), TriangulationMethod::DelaunayWithFlips);
    check_partition(d, Q);
    // Euler: a triangulation of a polygon with h holes and v vertices has v + 2h - 2 triangles.
    EXPECT_EQ(P.triangle_count(), d.vertex_count() + 2 * static_cast<int>(d.holes().size()) - 2);
    EXPECT_EQ(Q.triangle_count(), P.triangle_count());
  }
}

TEST(Partition, PotholesHasNoMoreCellsThanThePaper) {
  if (!polymtsp::testing::have_data("maps/potholes.txt")) GTEST_SKIP() << "shared data not found";
  const io::MapFile m = io::read_map_file(polymtsp::testing::data_file("maps/potholes.txt"));
  const Domain d(m.border, m.holes, m.scale);
  const ConvexPartition P(d);
  check_partition(d, P);
  EXPECT_EQ(d.vertex_count(), 153);  // paper Table 1: v = 153, h = 23, r = 75
  EXPECT_LE(P.cell_count(), 75);
}

TEST(Partition, AllIronHarvestMapsPartition) {
  const std::string dir = polymtsp::testing::data_dir() + "/maps/iron-harvest";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "shared data not found";
  int maps = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".txt" || e.path().filename().string().rfind("LICENSE", 0) == 0) continue;
    const io::MapFile m = io::read_map_file(e.path().string());
    const Domain d(m.border, m.holes, m.scale);
    const ConvexPartition P(d);
    SCOPED_TRACE(e.path().string());
    check_partition(d, P);
    ++maps;
  }
  EXPECT_EQ(maps, 18);
}

TEST(Locator, MatchesBruteForce) {
  std::mt19937_64 rng(11);
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const Environment env(polymtsp::testing::random_domain(seed, 5));
    const auto& P = env.partition();
    for (int i = 0; i < 2000; ++i) {
      const Point p = polymtsp::testing::random_point_in_box(rng, env.domain());
      const int c = env.locate(p);
      int brute = -1;
      for (int k = 0; k < P.cell_count() && brute < 0; ++k) {
        const auto pts = P.cell_points(k);
        if (point_in_convex(pts.data(), static_cast<int>(pts.size()), p) != PointInConvex::Outside) brute = k;
      }
      if (brute < 0) {
        ASSERT_EQ(c, -1);
        ASSERT_NE(env.domain().locate(p), PointLocation::Inside);
      } else {
        ASSERT_GE(c, 0);
        const auto pts = P.cell_points(c);
        ASSERT_NE(point_in_convex(pts.data(), static_cast<int>(pts.size()), p), PointInConvex::Outside);
        ASSERT_NE(env.domain().locate(p), PointLocation::Outside);
      }
    }
  }
}

// locate_from(from, p) answers `from` when that closed cell holds p and locate(p) otherwise: on
// random points, on cell vertices and on points of cell edges (shared edges are where a walk must
// not answer by itself), from every kind of start (the cell itself, a neighbour, a far cell).
TEST(Locator, LocateFromAgreesWithLocate) {
  std::mt19937_64 rng(12);
  int walked = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    const Environment env(polymtsp::testing::random_domain(seed, 5));
    const auto& P = env.partition();
    std::vector<Point> probes;
    for (int i = 0; i < 500; ++i) probes.push_back(polymtsp::testing::random_point_in_box(rng, env.domain()));
    for (int c = 0; c < P.cell_count(); ++c) {
      const auto pts = P.cell_points(c);
      probes.push_back(pts[0]);
      probes.push_back(lerp(pts[0], pts[1], 0.5));  // on an edge (exactly or within rounding)
    }
    std::uniform_int_distribution<int> any_cell(0, P.cell_count() - 1);
    for (const Point& p : probes) {
      const int want = env.locate(p);
      for (const int from : {want >= 0 ? want : 0, any_cell(rng)}) {
        const auto pts = P.cell_points(from);
        const bool in_from = point_in_convex(pts.data(), static_cast<int>(pts.size()), p) != PointInConvex::Outside;
        const int got = env.locator().locate_from(from, p);
        ASSERT_EQ(got, in_from ? from : want) << "p = (" << p.x << ", " << p.y << "), from " << from;
        // The walk alone answers the same or gives up (-1), never another cell.
        const int w = env.locator().walk(from, p);
        ASSERT_TRUE(w == -1 || w == got) << "walk answered " << w;
        walked += !in_from && w >= 0;
      }
    }
  }
  EXPECT_GT(walked, 1000);  // the walk itself found many cells other than the start
}

// The walk reaches a cell from its edge neighbours (the centroid of a convex cell is strictly
// inside it, one edge away) nearly always, and never answers another cell.
TEST(Locator, WalkFindsTheNeighbourCells) {
  int pairs = 0, found = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    const Environment env(polymtsp::testing::random_domain(seed, 5));
    const auto& P = env.partition();
    for (int c = 0; c < P.cell_count(); ++c) {
      Point g{0, 0};
      const auto pts = P.cell_points(c);
      for (const Point& q : pts) g = {g.x + q.x / pts.size(), g.y + q.y / pts.size()};
      ASSERT_EQ(point_in_convex(pts.data(), static_cast<int>(pts.size()), g), PointInConvex::Inside);
      for (const int nb : P.cell(c).neighbors) {
        if (nb < 0) continue;
        const int w = env.locator().walk(nb, g);
        ASSERT_TRUE(w == c || w == -1) << "from " << nb << " to cell " << c << ": walk answered " << w;
        ++pairs;
        found += w == c;
      }
    }
  }
  // 4184 of 4278 here: a visibility walk steps across the first edge the point lies beyond, which
  // can lead away (around an obstacle, or into a cycle); locate_from then asks the grid.
  EXPECT_GE(found, 0.95 * pairs) << found << " of " << pairs;
}

// Every vertex of the partition lies in some (closed) cell, so the locator must find one for each,
// including the vertices with the largest x or y, where the scaled bucket coordinate can round past
// the grid (regression: a border vertex at the maximum x was reported outside W).
TEST(Locator, FindsEveryVertexIncludingTheExtremes) {
  for (uint64_t seed = 1; seed <= 80; ++seed) {
    SCOPED_TRACE(seed);
    const Environment env(polymtsp::testing::random_domain(seed, 3 + seed % 3));
    const auto& P = env.partition();
    for (const Point& p : P.points()) {
      const int c = env.locate(p);
      ASSERT_GE(c, 0) << "vertex (" << p.x << ", " << p.y << ") not located";
      const auto pts = P.cell_points(c);
      ASSERT_NE(point_in_convex(pts.data(), static_cast<int>(pts.size()), p), PointInConvex::Outside);
    }
  }
}

TEST(SegmentWalk, MatchesNaiveVisibilityOnRandomSegments) {
  std::mt19937_64 rng(5);
  int visible = 0, total = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const Environment env(polymtsp::testing::random_domain(seed, 4));
    for (int i = 0; i < 3000; ++i) {
      const Point p = polymtsp::testing::random_point_in_box(rng, env.domain());
      const Point q = polymtsp::testing::random_point_in_box(rng, env.domain());
      if (env.domain().locate(p) != PointLocation::Inside || env.domain().locate(q) != PointLocation::Inside) continue;
      const bool want = naive_visible(env.domain(), p, q);
      ASSERT_EQ(env.visible(p, q), want) << "seed " << seed << " p=(" << p.x << "," << p.y << ") q=(" << q.x << "," << q.y << ")";
      visible += want;
      ++total;
    }
  }
  EXPECT_GT(visible, total / 10);
  EXPECT_LT(visible, total);
}

TEST(SegmentWalk, FromVertexAlongEdgesAndThroughVertices) {
  // Square room with a square hole; segments grazing the hole's corners and running along edges.
  const Environment env(Domain({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}, 1.0));
  const auto& P = env.partition();
  auto vid = [&](Point p) {
    for (int v = 0; v < P.vertex_count(); ++v)
      if (same_coordinates(P.point(v), p)) return v;
    return -1;
  };
  const int c44 = vid({4, 4}), c00 = vid({0, 0});
  EXPECT_EQ(env.walker().from_vertex(c44, {6, 4}), Visibility::Visible);  // along a hole edge
  EXPECT_EQ(env.walker().from_vertex(c44, {6, 6}), Visibility::Blocked);  // through the hole
  EXPECT_EQ(env.walker().from_vertex(c00, {6, 6}), Visibility::Blocked);  // diagonal through the hole
  EXPECT_EQ(env.walker().from_vertex(c00, {8, 8}), Visibility::Blocked);
  EXPECT_EQ(env.walker().from_vertex(c00, {4, 4}), Visibility::Visible);  // touches the corner
  EXPECT_TRUE(env.visible({2, 2}, {4, 4}));
  EXPECT_TRUE(env.visible({2, 4}, {8, 4}));    // along the hole's bottom edge, beyond both corners
  EXPECT_TRUE(env.visible({2, 6}, {6, 2}));    // touches only the corner (4,4)
  EXPECT_FALSE(env.visible({2, 8}, {8, 2}));   // through corners (4,6) and (6,4), and the hole between
  EXPECT_FALSE(env.visible({2, 6}, {10, 2}));  // enters the hole's left edge
  EXPECT_FALSE(env.visible({2, 5}, {8, 5}));   // straight through the hole
  EXPECT_TRUE(env.visible({0, 0}, {10, 10}) == false);
  EXPECT_TRUE(env.visible({2, 2}, {8, 2}));
}
