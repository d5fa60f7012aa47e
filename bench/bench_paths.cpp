// Geodesic preprocessing and queries (issue: geodesic distances).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "bench_support.hpp"
#include "polymtsp/mesh/environment.hpp"
#include "polymtsp/paths/geodesic_oracle.hpp"

using namespace polymtsp;

// Full preprocessing on one core: partition + visibility graph + all distance fields.
static void BM_Preprocess(benchmark::State& state, const char* rel) {
  const int n = static_cast<int>(state.range(0));
  const geometry::Domain d = bench::load_domain(rel);
  const auto cities = bench::random_cities(d, n, 1);
  for (auto _ : state) {
    mesh::Environment env{geometry::Domain(d)};
    paths::GeodesicOracle g(env, cities, 1);
    benchmark::DoNotOptimize(g.city_distance(0, n - 1));
    state.counters["edges"] = static_cast<double>(g.stats().edges);
    state.counters["vis_s"] = g.stats().visibility_seconds;
    state.counters["fields_s"] = g.stats().fields_seconds;
  }
}
BENCHMARK_CAPTURE(BM_Preprocess, cha02_2108v, "maps/iron-harvest/cha02.txt")->Arg(570)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Preprocess, rus01_2331v, "maps/iron-harvest/rus01.txt")->Arg(570)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Preprocess, potholes, "maps/potholes.txt")->Arg(282)->Unit(benchmark::kMillisecond);

// Preprocessing at scale (issue 16 item 3: <= 60 s on 2 threads, <= 2 GB): the stress map of
// scripts/make_large_map.py, args {g, cities, threads, node_queries}: g x g star holes of 5
// vertices; node_queries 0 builds the fields a solver without node queries reads (hgs, GENIUS:
// paths::FieldLayout::Paths above 1 GiB of exact fields), 1 those of the SOM. The full-size rows
// (g = 100: 50 004 vertices, 5 000 cities) take about a minute and 0.8 / 1.9 GB each: pick rows
// with --benchmark_filter (e.g. PreprocessStarGrid/40 for the mid-size ones).
static void BM_PreprocessStarGrid(benchmark::State& state) {
  const int g = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const bool node_queries = state.range(3) != 0;
  const geometry::Domain d = bench::star_grid_domain(g, 5, 7);
  const auto cities = bench::grid_corner_cities(g, n, 7);
  bench::reset_peak_rss();
  for (auto _ : state) {
    mesh::Environment env{geometry::Domain(d)};
    const paths::FieldLayout layout =
        paths::field_layout(env.partition().vertex_count(), static_cast<int>(cities.size()), node_queries);
    paths::GeodesicOracle o(env, cities, threads, {}, layout);
    benchmark::DoNotOptimize(o.city_distance(0, o.city_count() - 1));  // n may exceed the corners
    state.counters["vertices"] = static_cast<double>(g) * g * 5 + 4;
    state.counters["cities"] = o.city_count();  // at most the (g + 1)^2 grid corners
    state.counters["edges"] = static_cast<double>(o.stats().edges);
    state.counters["vis_s"] = o.stats().visibility_seconds;
    state.counters["fields_s"] = o.stats().fields_seconds;
    // CPU ms per field (all threads' CPU time of the fields stage / cities): robust to a busy VM.
    state.counters["field_cpu_ms"] = o.stats().fields_cpu_seconds * 1000.0 / o.city_count();
    state.counters["layout"] = static_cast<int>(o.layout());  // 0 Exact, 1 Compact, 2 Paths
    state.counters["peak_rss_mb"] = bench::peak_rss_mb();     // the domain, the oracle and its build
  }
}
BENCHMARK(BM_PreprocessStarGrid)
    ->Args({40, 2000, 1, 1})
    ->Args({40, 2000, 2, 1})
    ->Args({100, 5000, 2, 1})
    ->Args({100, 5000, 2, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

struct QueryFixture {
  geometry::Domain d;
  mesh::Environment env;
  std::vector<geometry::Point> cities;
  paths::GeodesicOracle g;
  std::vector<paths::Node> nodes;
  explicit QueryFixture(const char* rel)
      : d(bench::load_domain(rel)), env(geometry::Domain(d)), cities(bench::random_cities(d, 570, 1)), g(env, cities, 1) {
    for (const auto& p : bench::random_cities(d, 4096, 2)) nodes.push_back(g.make_node(p));
  }
};

static void BM_NodeCityApprox(benchmark::State& state, const char* rel) {
  static QueryFixture* f = nullptr;
  if (!f) f = new QueryFixture(rel);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f->g.node_city(f->nodes[i & 4095], static_cast<int>((i * 7919) % 570)));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_NodeCityApprox, rus01_2331v, "maps/iron-harvest/rus01.txt");

// Late-epoch situation: nodes close to their cities (moved 99 % of the way towards city c from a
// random node), shared by the benchmarks of one map.
struct NearFixture {
  QueryFixture q;
  std::vector<paths::Node> near;  // near[c]: a node near city c
  explicit NearFixture(const char* rel) : q(rel) {
    for (int c = 0; c < 570; ++c) near.push_back(q.g.move_toward_city(q.nodes[c], c, 0.99));
  }
};
static const NearFixture& near_fixture(const char* rel) {
  static std::map<std::string, std::unique_ptr<NearFixture>> fixtures;  // one per map, built on first use
  std::unique_ptr<NearFixture>& f = fixtures[rel];
  if (!f) f = std::make_unique<NearFixture>(rel);
  return *f;
}

static void BM_NodeCityNear(benchmark::State& state, const char* rel) {
  const NearFixture& f = near_fixture(rel);
  size_t i = 0;
  for (auto _ : state) {
    const int c = static_cast<int>(i % 570);
    benchmark::DoNotOptimize(f.q.g.node_city(f.near[c], c));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_NodeCityNear, rus01_2331v, "maps/iron-harvest/rus01.txt");

// The cheapest complete SOM move (issue 16 item 1's floor): a node near its city, which it sees
// from its cell, moved mu = 0.6 of the way (path query, the point on the segment, its cell).
static void BM_MoveNear(benchmark::State& state, const char* rel) {
  const NearFixture& f = near_fixture(rel);
  size_t i = 0;
  for (auto _ : state) {
    const int c = static_cast<int>(i % 570);
    benchmark::DoNotOptimize(f.q.g.move_toward_city(f.near[c], c, 0.6));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_MoveNear, rus01_2331v, "maps/iron-harvest/rus01.txt");

// The cheapest SOM-nm ring-edge query: two nodes near the same city (the second moved half of
// the rest of the way), one seeing the other.
static void BM_NodeNodeNear(benchmark::State& state, const char* rel) {
  const NearFixture& f = near_fixture(rel);
  std::vector<paths::Node> further;
  for (int c = 0; c < 570; ++c) further.push_back(f.q.g.move_toward_city(f.near[c], c, 0.5));
  size_t i = 0;
  for (auto _ : state) {
    const int c = static_cast<int>(i % 570);
    benchmark::DoNotOptimize(f.q.g.node_node(f.near[c], further[c]));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_NodeNodeNear, rus01_2331v, "maps/iron-harvest/rus01.txt");

static void BM_PointCityExact(benchmark::State& state, const char* rel) {
  static QueryFixture* f = nullptr;
  if (!f) f = new QueryFixture(rel);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f->g.point_city_distance(f->nodes[i & 4095].p, static_cast<int>((i * 7919) % 570)));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_PointCityExact, rus01_2331v, "maps/iron-harvest/rus01.txt");

BENCHMARK_MAIN();
