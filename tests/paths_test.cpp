#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/mesh/environment.hpp"
#include "polymtsp/paths/geodesic_oracle.hpp"
#include "support/brute_force.hpp"
#include "support/data_path.hpp"
#include "support/random_domain.hpp"

using namespace polymtsp;
using namespace polymtsp::geometry;
using polymtsp::paths::GeodesicOracle;

namespace {

std::vector<Point> random_free_points(const Domain& d, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Point> out;
  while (static_cast<int>(out.size()) < n) {
    const Point p = polymtsp::testing::random_point_in_box(rng, d);
    if (d.locate(p) == PointLocation::Inside) out.push_back(p);
  }
  return out;
}

double path_length(const std::vector<Point>& path) {
  double l = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) l += distance(path[i], path[i + 1]);
  return l;
}

// Exact distances equal the brute force; every path stays in W and has the reported length.
void check_against_brute_force(const mesh::Environment& env, const std::vector<Point>& cities) {
  const GeodesicOracle g(env, cities, 2);
  const auto ref = polymtsp::testing::brute_force_distances(env.domain(), cities);
  const int n = static_cast<int>(cities.size());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double d = g.city_distance(i, j);
      ASSERT_NEAR(d, ref[i][j], 1e-9 * std::max(1.0, ref[i][j])) << i << " " << j;
      ASSERT_EQ(d, g.city_distance(j, i));
      ASSERT_GE(d, distance(cities[i], cities[j]) * (1 - 1e-12));
      if (j <= i) continue;
      const auto path = g.city_path(i, j);
      ASSERT_TRUE(same_coordinates(path.front(), cities[i]));
      ASSERT_TRUE(same_coordinates(path.back(), cities[j]));
      ASSERT_NEAR(path_length(path), d, 1e-9 * std::max(1.0, d));
      for (size_t k = 0; k + 1 < path.size(); ++k)
        ASSERT_TRUE(polymtsp::testing::naive_segment_in_w(env.domain(), path[k], path[k + 1]) ||
                    env.visible(path[k], path[k + 1]))
            << "path segment leaves W";
    }
}

}  // namespace

TEST(Geodesic, ExactDistancesMatchBruteForceOnRandomDomains) {
  for (uint64_t seed = 1; seed <= 25; ++seed) {
    SCOPED_TRACE(seed);
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 3 + seed % 3));
    check_against_brute_force(env, random_free_points(env.domain(), 30, seed * 7));
  }
}

TEST(Geodesic, ExactDistancesMatchBruteForceOnPotholes) {
  if (!polymtsp::testing::have_data("maps/potholes.txt")) GTEST_SKIP() << "shared data not found";
  const io::MapFile m = io::read_map_file(polymtsp::testing::data_file("maps/potholes.txt"));
  const mesh::Environment env(Domain(m.border, m.holes, m.scale));
  check_against_brute_force(env, random_free_points(env.domain(), 110, 99));
}

TEST(Geodesic, TriangleInequalityAndPointQueries) {
  for (uint64_t seed = 30; seed <= 40; ++seed) {
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 4));
    const auto cities = random_free_points(env.domain(), 25, seed);
    const GeodesicOracle g(env, cities, 1);
    for (int i = 0; i < 25; ++i)
      for (int j = 0; j < 25; ++j)
        for (int k = 0; k < 25; k += 3) ASSERT_LE(g.city_distance(i, j), g.city_distance(i, k) + g.city_distance(k, j) + 1e-9);
    // Exact point-city query at a city's own position equals the city-city distance.
    for (int i = 0; i < 25; ++i)
      for (int j = 0; j < 25; ++j) ASSERT_NEAR(g.point_city_distance(cities[i], j), g.city_distance(i, j), 1e-9);
    // Approximations never undercut the exact value (random node positions in W).
    const auto pts = random_free_points(env.domain(), 200, seed + 1000);
    for (const Point& p : pts) {
      const auto v = g.make_node(p);
      for (int c = 0; c < 25; c += 2) {
        const double exact = g.point_city_distance(p, c);
        ASSERT_GE(g.node_city(v, c), exact - 1e-9);
        ASSERT_GE(g.approx_node_city_path(v, c, false, nullptr), g.node_city(v, c) - 1e-12);
        const auto w = g.move_toward_city(v, c, 0.37);
        ASSERT_NE(env.domain().locate(w.p), PointLocation::Outside);
        ASSERT_GE(w.cell, 0);
      }
      const auto u = g.make_node(pts[(&p - pts.data() + 1) % pts.size()]);
      ASSERT_GE(g.node_node(v, u), distance(v.p, u.p));
    }
  }
}

// §4.4 node-node: the straight segment when the nodes see each other, else the least
// |a, w1| + |S(w1, w2)| + |w2, b| over the vertices w1, w2 of their cells, with S from the
// independent brute force over all map vertices (the oracle's vertex rows skip the city edges).
TEST(Geodesic, NodeNodeEqualsTheCellVertexFormulaOnBruteForceDistances) {
  for (uint64_t seed = 41; seed <= 46; ++seed) {
    SCOPED_TRACE(seed);
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 3 + seed % 3));
    const GeodesicOracle g(env, random_free_points(env.domain(), 12, seed), 1);
    const auto& P = env.partition();
    const std::vector<Point>& verts = P.points();
    const auto S = polymtsp::testing::brute_force_distances(env.domain(), verts);
    const auto pts = random_free_points(env.domain(), 120, seed + 500);
    int bent = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      const auto a = g.make_node(pts[i]), b = g.make_node(pts[(i * 7 + 3) % pts.size()]);
      double want = distance(a.p, b.p);
      if (env.walker().from_point(a.p, a.cell, b.p) != mesh::Visibility::Visible) {
        ++bent;
        want = INFINITY;
        for (int w1 : P.cell(a.cell).vertices)
          for (int w2 : P.cell(b.cell).vertices)
            want = std::min(want, distance(a.p, verts[w1]) + S[w1][w2] + distance(verts[w2], b.p));
      }
      ASSERT_NEAR(g.node_node(a, b), want, 1e-9 * std::max(1.0, want)) << i;
    }
    EXPECT_GT(bent, 10);
  }
}

TEST(Geodesic, BadInputGetsClearErrors) {
  const mesh::Environment env(Domain({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}, 1.0));
  try {
    GeodesicOracle g(env, {{1, 1}, {5, 5}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "city 1 at (5, 5) is outside the free space");
  }
  const GeodesicOracle g(env, {{1, 1}, {9, 9}});
  EXPECT_THROW(g.make_node({5, 5}), InputError);
  EXPECT_THROW(g.point_city_distance({11, 5}, 0), InputError);
  EXPECT_NEAR(g.city_distance(0, 1), 2 * std::hypot(3, 5), 1e-12);  // around a corner of the hole
}

TEST(Geodesic, CityOnAnObstacleEdgeCollinearWithADiagonal) {
  // Fuzzer finding: (2, 5) lies on obstacle 1's left edge, on the line of the diagonal
  // (2, 8)-(2, 10.5); it was taken as a start of the cell across that diagonal.
  const mesh::Environment env(Domain(
      {{0, 0}, {30, 0}, {30, 20}, {0, 20}},
      {{{2, 2}, {3, 2}, {3, 8}, {2, 8}}, {{2, 10.5}, {3, 10.5}, {3, 16.5}, {2, 16.5}}, {{5.4, 2}, {6.4, 2}, {6.4, 8}, {5.4, 8}}},
      1.0));
  check_against_brute_force(env, {{4, 9.25}, {2, 5}, {1, 1}, {2, 12}, {3, 5}, {9, 9}});
}

TEST(Geodesic, CitiesOnTheBoundaryMatchBruteForce) {
  for (uint64_t seed = 50; seed <= 65; ++seed) {
    SCOPED_TRACE(seed);
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 3));
    std::vector<Point> cities = random_free_points(env.domain(), 12, seed);
    // Cities exactly on the boundary: every other vertex of every hole and of the border
    // (exact coordinates, so the brute-force reference is exact too; rounded edge points would
    // make its midpoint test unreliable).
    for (const auto& h : env.domain().holes())
      for (size_t i = 0; i < h.size(); i += 2) cities.push_back(h[i]);
    for (size_t i = 0; i < env.domain().border().size(); i += 3) cities.push_back(env.domain().border()[i]);
    check_against_brute_force(env, cities);
  }
}

// The visibility index answers the same through its dense table and its binary search, and every
// visibility it reports is a segment inside W (it is sound; it may miss grazing rays).
TEST(VisibilityIndex, DenseAndSparseLookupsAgreeAndAreSound) {
  std::mt19937_64 rng(77);
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE(seed);
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 4));
    const auto& P = env.partition();
    const std::vector<Point> cities = random_free_points(env.domain(), 20, seed + 100);
    const paths::CityCells cc(env, cities);
    paths::VisibilityExpander ex(env, cities, cc);
    const int V = P.vertex_count(), N = V + static_cast<int>(cities.size());
    std::vector<Point> node_points(N);
    std::vector<std::vector<paths::ConeRecord>> cones(N);
    for (int u = 0; u < N; ++u) {
      node_points[u] = u < V ? P.point(u) : cities[u - V];
      ex.record_cones(&cones[u]);
      if (u < V && P.is_reflex(u))
        ex.from_vertex(
            u, [](int) {}, [](int) {});
      if (u >= V)
        ex.from_point(
            cities[u - V], cc.cell_of(u - V), u - V, [](int) {}, [](int) {});
      ex.record_cones(nullptr);
    }
    const paths::VisibilityIndex dense(P.cell_count(), node_points, cones);
    const paths::VisibilityIndex sparse(P.cell_count(), node_points, cones, 0);
    ASSERT_TRUE(dense.dense());
    ASSERT_FALSE(sparse.dense());
    int seen = 0;
    for (int q = 0; q < 3000; ++q) {
      const Point p = random_free_points(env.domain(), 1, rng())[0];
      const int cell = env.locate(p);
      ASSERT_GE(cell, 0);
      const int node = static_cast<int>(rng() % N);
      const bool a = dense.visible(p, cell, node), b = sparse.visible(p, cell, node);
      ASSERT_EQ(a, b) << "node " << node;
      if (a) {
        ++seen;
        ASSERT_TRUE(polymtsp::testing::naive_segment_in_w(env.domain(), p, node_points[node]));
      }
    }
    EXPECT_GT(seen, 0);
  }
}

// Preprocessing progress: the oracle's stages report in order, done never decreases within a
// stage, and each stage ends with done == total once (whatever the thread count).
TEST(Geodesic, PreprocessingProgressReportsBothStagesToTheEnd) {
  const mesh::Environment env(polymtsp::testing::random_domain(7, 4));
  const auto cities = random_free_points(env.domain(), 40, 7);
  for (int threads : {1, 2}) {
    std::vector<std::tuple<paths::PreprocessStage, int, int>> calls;
    const GeodesicOracle g(env, cities, threads,
                           [&](paths::PreprocessStage s, int done, int total) { calls.emplace_back(s, done, total); });
    ASSERT_FALSE(calls.empty());
    std::map<paths::PreprocessStage, int> last_done, ends;
    for (const auto& [s, done, total] : calls) {
      if (last_done.count(s)) {
        ASSERT_GE(done, last_done[s]);
      }
      ASSERT_LE(done, total);
      last_done[s] = done;
      if (done == total) ++ends[s];
    }
    for (auto s :
         {paths::PreprocessStage::VisibilityGraph, paths::PreprocessStage::GraphIndex, paths::PreprocessStage::FieldSetup,
          paths::PreprocessStage::DistanceFields, paths::PreprocessStage::FieldChecks})
      EXPECT_EQ(ends[s], 1) << paths::stage_name(s);
    EXPECT_EQ(ends.size(), 5u);
    EXPECT_EQ(std::get<0>(calls.front()), paths::PreprocessStage::VisibilityGraph);
    EXPECT_EQ(std::get<0>(calls.back()), paths::PreprocessStage::FieldChecks);
  }
}

// Issue 16 item 3: the compact layout of large maps answers every exact query bit for bit as the
// exact layout (same Dijkstra, doubles kept for city pairs, vertex values re-summed along the
// chain) and differs in node_city only by the float rounding of vertex values.
TEST(Geodesic, CompactFieldsGiveTheSameExactAnswers) {
  for (uint64_t seed = 50; seed <= 55; ++seed) {
    SCOPED_TRACE(seed);
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 3 + seed % 3));
    const auto cities = random_free_points(env.domain(), 20, seed);
    const GeodesicOracle ex(env, cities, 2, {}, paths::FieldLayout::Exact);
    const GeodesicOracle co(env, cities, 2, {}, paths::FieldLayout::Compact);
    ASSERT_EQ(co.layout(), paths::FieldLayout::Compact);
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        ASSERT_EQ(ex.city_distance(i, j), co.city_distance(i, j));
        const auto a = ex.city_path(i, j), b = co.city_path(i, j);
        ASSERT_EQ(a.size(), b.size());
        for (size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(same_coordinates(a[k], b[k]));
      }
    const int V = env.partition().vertex_count();
    for (int c = 0; c < 20; ++c)
      for (int w = 0; w < V; ++w) ASSERT_NEAR(co.field(c, w), ex.field(c, w), 1e-7 * ex.field(c, w));
    for (const Point& p : random_free_points(env.domain(), 100, seed + 500)) {
      const auto v = ex.make_node(p);
      for (int c = 0; c < 20; c += 3) {
        ASSERT_EQ(co.point_city_distance(p, c), ex.point_city_distance(p, c));
        ASSERT_NEAR(co.node_city(v, c), ex.node_city(v, c), 1e-6 * ex.node_city(v, c));
      }
    }
  }
}

// The Dijkstra's bookkeeping (issue 16 item 3: one edge record per edge, improving edges filtered
// before they are applied): every reached node's predecessor is the field's city or a reflex
// vertex and gives its value exactly (the value is the predecessor's plus the segment length, the
// same double sum), unreached nodes have none, and both layouts store the same predecessors.
TEST(Geodesic, FieldPredecessorsReproduceEveryValueExactly) {
  for (uint64_t seed = 60; seed <= 64; ++seed) {
    SCOPED_TRACE(seed);
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 3 + seed % 3));
    const auto cities = random_free_points(env.domain(), 15, seed);
    const GeodesicOracle ex(env, cities, 2, {}, paths::FieldLayout::Exact);
    const GeodesicOracle co(env, cities, 1, {}, paths::FieldLayout::Compact);
    const auto& P = env.partition();
    const int V = P.vertex_count(), N = V + 15;
    const auto point = [&](int node) { return node < V ? P.point(node) : cities[node - V]; };
    int reached = 0;
    for (int c = 0; c < 15; ++c) {
      const auto row = ex.field_row(c);
      const auto pred = ex.pred_row(c), cpred = co.pred_row(c);
      ASSERT_EQ(row[V + c], 0.0);
      ASSERT_EQ(pred[V + c], -1);
      for (int w = 0; w < N; ++w) {
        ASSERT_EQ(pred[w], cpred[w]) << c << " " << w;
        if (w == V + c) continue;
        const int p = pred[w];
        if (!std::isfinite(row[w])) {
          ASSERT_EQ(p, -1) << c << " " << w;
          continue;
        }
        ASSERT_TRUE(p == V + c || (p >= 0 && p < V && P.is_reflex(p))) << c << " " << w << " " << p;
        ASSERT_EQ(row[w], row[p] + distance(point(p), point(w))) << c << " " << w;
        ++reached;
      }
    }
    EXPECT_GT(reached, 15 * V / 2);  // the random domains are connected: most nodes are reached
  }
}

// Issue 16 item 3: the Paths layout (no vertex values, for solvers without node queries) answers
// every query bit for bit as the Exact layout: city distances and paths from the same doubles and
// predecessors, vertex values re-summed along the chain, so point and node queries and moves too.
TEST(Geodesic, PathsLayoutAnswersEveryQueryAsExact) {
  for (uint64_t seed = 70; seed <= 74; ++seed) {
    SCOPED_TRACE(seed);
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 3 + seed % 3));
    const auto cities = random_free_points(env.domain(), 16, seed);
    const GeodesicOracle ex(env, cities, 2, {}, paths::FieldLayout::Exact);
    const GeodesicOracle pa(env, cities, 1, {}, paths::FieldLayout::Paths);
    ASSERT_EQ(pa.layout(), paths::FieldLayout::Paths);
    const int V = env.partition().vertex_count();
    for (int i = 0; i < 16; ++i) {
      for (int j = 0; j < 16; ++j) {
        ASSERT_EQ(ex.city_distance(i, j), pa.city_distance(i, j));
        const auto a = ex.city_path(i, j), b = pa.city_path(i, j);
        ASSERT_EQ(a.size(), b.size());
        for (size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(same_coordinates(a[k], b[k]));
      }
      // Vertex values (city values: city_distance above, which reads the smaller index's field).
      for (int w = 0; w < V; ++w) ASSERT_EQ(pa.field(i, w), ex.field(i, w)) << i << " " << w;
    }
    for (const Point& p : random_free_points(env.domain(), 60, seed + 700)) {
      const auto v = ex.make_node(p);
      for (int c = 0; c < 16; c += 3) {
        ASSERT_EQ(pa.point_city_distance(p, c), ex.point_city_distance(p, c));
        ASSERT_EQ(pa.node_city(v, c), ex.node_city(v, c));
        for (double t : {1e-9, 0.3, 0.6}) {
          const auto m = ex.move_toward_city(v, c, t), n = pa.move_toward_city(v, c, t);
          ASSERT_TRUE(same_coordinates(m.p, n.p));
          ASSERT_EQ(m.cell, n.cell);
        }
      }
    }
  }
}

// The layout switches where the exact fields pass 1 GiB, and the memory figure follows it.
TEST(Geodesic, FieldLayoutAndBytes) {
  EXPECT_EQ(paths::field_layout(2108, 571), paths::FieldLayout::Exact);
  EXPECT_DOUBLE_EQ(paths::field_bytes(2108, 571), 571.0 * (2108 + 571) * 12);
  EXPECT_EQ(paths::field_layout(50004, 5001), paths::FieldLayout::Compact);
  EXPECT_DOUBLE_EQ(paths::field_bytes(50004, 5001), 5001.0 * 50004 * 4 + 5001.0 * 5000 / 2 * 8 + 5001.0 * 55005 * 2);
  EXPECT_LT(paths::field_bytes(50004, 5001), 0.5 * 5001.0 * 55005 * 12);
  // Without node queries: no vertex values above the bound, the same Exact fields below it.
  EXPECT_EQ(paths::field_layout(50004, 5001, false), paths::FieldLayout::Paths);
  EXPECT_DOUBLE_EQ(paths::field_bytes(50004, 5001, false), 5001.0 * 5000 / 2 * 8 + 5001.0 * 55005 * 2);
  EXPECT_EQ(paths::field_layout(2108, 571, false), paths::FieldLayout::Exact);
  EXPECT_DOUBLE_EQ(paths::field_bytes(2108, 571, false), 571.0 * (2108 + 571) * 12);
}
