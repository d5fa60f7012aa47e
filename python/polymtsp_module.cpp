// The polymtsp Python module (_core, re-exported by the polymtsp package): thin pybind11 wiring
// over the C++ facade (polymtsp/polymtsp.hpp). No planning logic lives here: each function
// converts its arguments, calls the library and converts the result. Lengths are world units,
// coordinates map units, as in plan.json (docs/PLAN_FORMAT.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "polymtsp/paths/geodesic_oracle.hpp"
#include "polymtsp/polymtsp.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/problem/problem_input.hpp"

namespace py = pybind11;
using polymtsp::geometry::Point;
using ProblemPtr = std::shared_ptr<polymtsp::Problem>;

namespace {

// ---- conversions ---------------------------------------------------------------------------

// Points from anything numpy reads as an (N, 2) array of numbers: a list of pairs, a tuple, an
// ndarray. `field` names the argument in the ValueError.
std::vector<Point> to_points(const py::handle& obj, const std::string& field) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  } catch (const py::error_already_set&) {
    a = {};
  }
  if (!a) throw polymtsp::InputError(field, "must be a sequence of (x, y) pairs of numbers");
  if (a.size() == 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw polymtsp::InputError(
        field, "must be an (N, 2) array of (x, y) pairs, got shape " +
                   std::string(py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))));
  std::vector<Point> out(static_cast<size_t>(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[static_cast<size_t>(i)] = {r(i, 0), r(i, 1)};
  return out;
}

py::array_t<double> to_array(const std::vector<Point>& pts, Point shift = {}) {
  py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (size_t i = 0; i < pts.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = pts[i].x + shift.x;
    w(static_cast<py::ssize_t>(i), 1) = pts[i].y + shift.y;
  }
  return a;
}

// Python objects <-> JSON through the json module: one set of rules (bool stays bool, int int).
// `field` names the argument in errors: NaN and infinities (allow_nan=False: JSON has none),
// objects json cannot write, and what the C++ parser cannot read back (an int beyond a double's
// range, a lone surrogate) are ValueErrors naming it, not the JSON library's parse errors.
nlohmann::json to_json(const py::handle& obj, const std::string& field) {
  std::string text;
  try {
    text = py::module_::import("json").attr("dumps")(obj, py::arg("allow_nan") = false).cast<std::string>();
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError) && !e.matches(PyExc_OverflowError) &&
        !e.matches(PyExc_RecursionError))
      throw;
    throw polymtsp::InputError(field, "cannot be written as JSON: " + py::str(e.value()).cast<std::string>());
  }
  // Strict as the files: json.dumps writes the keys 1 and "1" of one dict both as "1".
  try {
    return polymtsp::parse_json_document(text);
  } catch (const polymtsp::InputError& e) {
    const std::string why = e.what();
    // Malformed text can only come from values json.dumps writes but JSON cannot read back.
    if (why.rfind("not valid JSON", 0) == 0)
      throw polymtsp::InputError(field, "holds a number beyond a double's range or a string with a lone surrogate");
    throw polymtsp::InputError(field, why);
  }
}
py::object from_json(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// ProblemOptions from the keyword arguments every Problem constructor shares. `depot`: None
// (the input's default), "center", "X,Y" or "city:I" (problem::parse_depot), an (x, y) pair
// (map units) or an int (an input city, 0-based).
// `solvers`: None, or the solvers the problem will be planned with, each a name or a (name,
// params) pair: the problem then asks ProblemOptions::node_queries of exactly those runs.
std::vector<std::pair<std::string, nlohmann::json>> solver_runs(const py::object& solvers) {
  if (py::isinstance<py::str>(solvers) || !py::isinstance<py::sequence>(solvers))
    throw polymtsp::InputError("solvers", "must be a list of solver names or (name, params) pairs");
  std::vector<std::pair<std::string, nlohmann::json>> runs;
  size_t i = 0;
  for (const py::handle item : solvers) {
    const std::string field = "solvers[" + std::to_string(i++) + "]";
    std::pair<std::string, nlohmann::json> run{"", nlohmann::json::object()};
    if (py::isinstance<py::str>(item)) {
      run.first = item.cast<std::string>();
    } else if (py::isinstance<py::tuple>(item) && py::len(item) == 2 && py::isinstance<py::str>(item[py::int_(0)]) &&
               py::isinstance<py::dict>(item[py::int_(1)])) {
      run.first = item[py::int_(0)].cast<std::string>();
      run.second = to_json(item[py::int_(1)], field + " params");
    } else {
      throw polymtsp::InputError(field, "must be a solver name or a (name, params dict) pair");
    }
    // Unknown names and bad parameters are refused now, naming the entry, not at the first plan.
    try {
      polymtsp::solvers::resolve_params(polymtsp::solvers::find_solver(run.first), run.second);
    } catch (const polymtsp::InputError& e) {
      throw polymtsp::InputError(field + ": " + e.what());
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

polymtsp::ProblemOptions problem_options(std::optional<double> robot_radius, std::optional<double> scale, const py::object& depot,
                                         int threads, const py::object& fleet, const py::object& solvers = py::none(),
                                         std::optional<double> exact_field_limit = std::nullopt) {
  polymtsp::ProblemOptions opt;
  if (exact_field_limit) opt.exact_field_limit = *exact_field_limit;  // checked by the library
  if (!solvers.is_none()) {
    auto runs = solver_runs(solvers);
    opt.node_queries = [runs = std::move(runs)](int goals) { return polymtsp::solvers::any_node_queries(runs, goals); };
  }
  // The fleet as fleet.json states it (docs/FLEET.md): a dict, checked by the library's parser.
  if (!fleet.is_none()) {
    if (!py::isinstance<py::dict>(fleet))
      throw polymtsp::InputError("fleet", "must be a dict like fleet.json ({\"robots\": [...]})");
    opt.fleet = polymtsp::problem::fleet_from_document(to_json(fleet, "fleet"), "fleet");
  }
  if (robot_radius && !(std::isfinite(*robot_radius) && *robot_radius >= 0))
    throw polymtsp::InputError("robot_radius", "must be a finite number >= 0, got " + std::to_string(*robot_radius));
  if (scale && !polymtsp::problem::acceptable_scale(*scale))
    throw polymtsp::InputError("scale", polymtsp::problem::scale_rule(*scale));
  if (threads < 0) throw polymtsp::InputError("threads", "must be >= 0 (0: all cores), got " + std::to_string(threads));
  opt.robot_radius = robot_radius;
  opt.scale = scale;
  opt.threads = threads;
  if (depot.is_none()) return opt;
  if (py::isinstance<py::str>(depot)) {
    polymtsp::problem::parse_depot(depot.cast<std::string>(), opt);
  } else if (py::isinstance<py::int_>(depot) && !py::isinstance<py::bool_>(depot)) {
    opt.depot = polymtsp::problem::DepotRule::InputCity;
    opt.depot_city = depot.cast<int>();
  } else {
    const std::vector<Point> p = to_points(py::make_tuple(depot), "depot");
    opt.depot = polymtsp::problem::DepotRule::Point;
    opt.depot_point = p.at(0);
  }
  return opt;
}

// Builds a Problem without the GIL: preprocessing (visibility graph, distance fields) can take
// seconds on a large map and does not touch Python objects.
template <class Build>
ProblemPtr build_problem(Build&& build) {
  py::gil_scoped_release release;
  return std::make_shared<polymtsp::Problem>(build());
}

// ---- planning ------------------------------------------------------------------------------

/// A plan and the Problem it was made for (to_json needs both).
struct PyPlan {
  polymtsp::Plan plan;
  ProblemPtr problem;
};

// How often a long solve looks for Ctrl-C: the solver runs on a worker thread while the calling
// (main) thread, without the GIL, wakes this often to run Python's signal handlers
// (PyErr_CheckSignals works on the main thread only). On an exception from a handler
// (KeyboardInterrupt) the solver is cancelled (PlanRequest::cancel), joined and the exception
// raised.
constexpr auto kSignalPoll = std::chrono::milliseconds(50);

polymtsp::Plan plan_interruptibly(const polymtsp::Problem& pr, polymtsp::PlanRequest rq) {
  std::atomic<bool> cancel{false};
  rq.cancel = &cancel;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  polymtsp::Plan result;
  bool interrupted = false;
  std::thread worker;
  {
    py::gil_scoped_release release;
    worker = std::thread([&] {
      try {
        result = polymtsp::plan(pr, rq);
      } catch (...) {
        error = std::current_exception();
      }
      const std::lock_guard lock(m);
      done = true;
      cv.notify_all();
    });
    std::unique_lock lock(m);
    while (!cv.wait_for(lock, kSignalPoll, [&] { return done; }) && !interrupted) {
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) interrupted = true;  // the handler's exception stays set
      }
      if (interrupted) cancel = true;
      lock.lock();
    }
    cv.wait(lock, [&] { return done; });
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
  return result;
}

PyPlan py_plan(const ProblemPtr& pr, int robots, const std::string& solver, uint64_t seed, std::optional<double> time_limit,
               const py::object& params) {
  // pybind11 passes None as an empty holder.
  if (!pr) throw py::type_error("plan(): problem must be a polymtsp.Problem, got None");
  polymtsp::PlanRequest rq;
  rq.robots = robots;
  rq.solver = solver;
  rq.seed = seed;
  rq.time_limit = time_limit;
  if (!params.is_none()) {
    if (!py::isinstance<py::dict>(params)) throw polymtsp::InputError("params", "must be a dict of solver parameters");
    rq.params = to_json(params, "params");
  }
  return {plan_interruptibly(*pr, rq), pr};
}

// ---- sensing -------------------------------------------------------------------------------

// Sensing locations of a map file, as `polymtsp sense MAP --range D --out F` places them: every
// free-space component after inflation by the robot radius, coordinates as the file holds them.
// A file name from Python: a str may hold NUL, where the operating system's name would end (a
// silently shorter name, another file).
const std::string& checked_path(const std::string& path, const char* field) {
  if (path.find('\0') != std::string::npos) throw polymtsp::InputError(field, "contains a NUL byte, which no file name can");
  return path;
}

py::array_t<double> py_sense(const std::string& path, double range, std::optional<double> robot_radius, uint64_t seed) {
  checked_path(path, "map");
  if (!(std::isfinite(range) && range > 0))
    throw polymtsp::InputError("range", "must be a positive number (world units), got " + std::to_string(range));
  std::vector<Point> locations;
  Point origin{};
  {
    py::gil_scoped_release release;
    polymtsp::io::MapFile file = polymtsp::io::read_map_file(path);
    if (!file.has_map)
      throw polymtsp::InputError(path + ": sensing needs a map (a " + polymtsp::io::format_name(file.format) +
                                 " instance has no obstacles)");
    origin = file.origin;
    const double scale = file.scale;
    auto comps =
        polymtsp::problem::free_space(polymtsp::io::problem_input(file), robot_radius.value_or(file.robot_radius)).components;
    std::vector<std::unique_ptr<polymtsp::mesh::Environment>> envs;
    polymtsp::sensing::Components w;
    for (auto& d : comps) {
      envs.push_back(std::make_unique<polymtsp::mesh::Environment>(std::move(d)));
      w.push_back(envs.back().get());
    }
    polymtsp::sensing::PlacementParams prm;
    prm.range = range / scale;  // map units
    prm.seed = seed;
    for (const auto& r : polymtsp::sensing::place_sensors(w, prm))
      locations.insert(locations.end(), r.locations.begin(), r.locations.end());
    polymtsp::sensing::make_representable(w, locations, origin);
  }
  return to_array(locations, origin);
}

// The exact geodesic city-city matrix (world units) in input order, as `polymtsp distances`.
py::array_t<double> py_distances(const polymtsp::Problem& pr) {
  const auto n = static_cast<py::ssize_t>(pr.input_cities().size());
  py::array_t<double> a({n, n});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (py::ssize_t j = 0; j < n; ++j)
      w(i, j) =
          pr.oracle().city_distance(pr.oracle_index(static_cast<int>(i)), pr.oracle_index(static_cast<int>(j))) * pr.scale();
  return a;
}

// ---- bindings, one function per class --------------------------------------------------------

void bind_problem(py::module_& m) {
  py::class_<polymtsp::Problem, std::shared_ptr<polymtsp::Problem>>(
      m, "Problem",
      "A planning problem: the free space (or none, for a Euclidean instance), the cities in input order and the\n"
      "depot. Immutable; build it with from_file, from_polygon or from_points.")
      .def_static(
          "from_file",
          [](const std::string& path, std::optional<double> robot_radius, std::optional<double> scale, const py::object& depot,
             std::optional<std::string> cities, int threads, const py::object& fleet, const py::object& solvers,
             std::optional<double> exact_field_limit) {
            const auto opt = problem_options(robot_radius, scale, depot, threads, fleet, solvers, exact_field_limit);
            checked_path(path, "path");
            if (cities) checked_path(*cities, "cities");
            return build_problem([&] { return polymtsp::io::load_problem(path, opt, cities); });
          },
          py::arg("path"), py::kw_only(), py::arg("robot_radius") = py::none(), py::arg("scale") = py::none(),
          py::arg("depot") = py::none(), py::arg("cities") = py::none(), py::arg("threads") = 0, py::arg("fleet") = py::none(),
          py::arg("solvers") = py::none(), py::arg("exact_field_limit") = py::none(),
          "Reads a map or instance file (any format `polymtsp solve` reads) and builds its Problem.\n\n"
          "robot_radius: world units (>= 0), default the file's ROBOT_RADIUS or 0; scale: world units per map unit\n"
          "(in [1e-9, 1e9]), default the file's; depot: None, 'center', 'X,Y', 'city:I', an (x, y) pair or an input city index;\n"
          "cities: a separate city file; threads: preprocessing threads (0 = all cores); fleet: a dict in the form\n"
          "of fleet.json (docs/FLEET.md: per robot start, end 'start'|'open'|[x, y], max_length, speed, name);\n"
          "solvers: None (any solver), or the solvers you will plan with, each a name or a (name, params) pair:\n"
          "when none of them asks the SOM's node queries (e.g. ['hgs'] above 500 goals, ['genius-fast']), a map\n"
          "whose exact distance fields pass 1 GiB keeps half the memory (field_layout 'paths'); a SOM plan on\n"
          "such a problem is then refused. exact_field_limit: bytes (>= 0), where that boundary lies (default\n"
          "1 GiB of exact fields; lower it to save memory: 'compact' fields, or 'paths' without node queries).\n"
          "Raises ValueError with the library's message for bad input.")
      .def_static(
          "from_polygon",
          [](const py::object& border, const py::object& holes, const py::object& cities, std::optional<double> robot_radius,
             std::optional<double> scale, const py::object& depot, int threads, const py::object& fleet,
             const py::object& solvers, std::optional<double> exact_field_limit) {
            const std::vector<Point> b = to_points(border, "border");
            std::vector<std::vector<Point>> h;
            size_t i = 0;
            for (const py::handle hole : holes) h.push_back(to_points(hole, "holes[" + std::to_string(i++) + "]"));
            const std::vector<Point> c = to_points(cities, "cities");
            const auto opt = problem_options(robot_radius, scale, depot, threads, fleet, solvers, exact_field_limit);
            return build_problem([&] { return polymtsp::Problem::from_polygon(b, h, c, opt); });
          },
          py::arg("border"), py::arg("holes") = py::list(), py::arg("cities") = py::list(), py::kw_only(),
          py::arg("robot_radius") = py::none(), py::arg("scale") = py::none(), py::arg("depot") = py::none(),
          py::arg("threads") = 0, py::arg("fleet") = py::none(), py::arg("solvers") = py::none(),
          py::arg("exact_field_limit") = py::none(),
          "A map in memory: border the outer ring, holes the obstacles, cities the goals, each a list of (x, y)\n"
          "pairs or an (N, 2) numpy array in map units (rings closed implicitly, any orientation). Options as\n"
          "from_file; the default depot is the center depot (paper section 6).")
      .def_static(
          "from_points",
          [](const py::object& cities, std::optional<double> scale, const py::object& depot, const py::object& fleet) {
            const std::vector<Point> c = to_points(cities, "cities");
            const auto opt = problem_options(std::nullopt, scale, depot, 0, fleet);
            return build_problem([&] { return polymtsp::Problem::from_points(c, opt); });
          },
          py::arg("cities"), py::kw_only(), py::arg("scale") = py::none(), py::arg("depot") = py::none(),
          py::arg("fleet") = py::none(), "A Euclidean instance (no obstacles); the default depot is cities[0].")
      .def_property_readonly("name", &polymtsp::Problem::name, "instance name or file stem ('' in memory)")
      .def_property_readonly("scale", &polymtsp::Problem::scale, "world units per map unit")
      .def_property_readonly("robot_radius", &polymtsp::Problem::robot_radius, "world units (0 without a map)")
      .def_property_readonly("has_map", &polymtsp::Problem::has_map, "False for a Euclidean instance")
      .def_property_readonly(
          "cities", [](const polymtsp::Problem& p) { return to_array(p.input_cities(), p.origin()); },
          "(n, 2) array of the input cities, map units, input order")
      .def_property_readonly(
          "depot",
          [](const polymtsp::Problem& p) {
            const Point d = p.depot() + p.origin();
            return py::make_tuple(d.x, d.y);
          },
          "(x, y) of the depot, map units")
      .def_property_readonly(
          "depot_city",
          [](const polymtsp::Problem& p) { return p.depot_is_input_city() ? py::cast(p.depot_input_index()) : py::none(); },
          "input index of the depot city, or None when the depot is an added point")
      .def_property_readonly("preprocessing_seconds", &polymtsp::Problem::preprocessing_seconds)
      .def_property_readonly(
          "field_layout",
          [](const polymtsp::Problem& p) -> py::object {
            const auto* geo = dynamic_cast<const polymtsp::paths::GeodesicOracle*>(&p.oracle());
            if (!geo) return py::none();
            switch (geo->layout()) {
              case polymtsp::paths::FieldLayout::Exact:
                return py::str("exact");
              case polymtsp::paths::FieldLayout::Compact:
                return py::str("compact");
              case polymtsp::paths::FieldLayout::Paths:
                return py::str("paths");
            }
            return py::none();
          },
          "how the distance fields are stored: 'exact' (doubles), 'compact' (float vertex values, exact city\n"
          "distances; above 1 GiB of exact fields), 'paths' (no vertex values: the problem was built with solvers\n"
          "that ask no node queries); None for a Euclidean instance (docs/PERFORMANCE.md)")
      .def("__repr__", [](const polymtsp::Problem& p) {
        return "<polymtsp.Problem '" + p.name() + "': " + std::to_string(p.input_cities().size()) + " cities, " +
               (p.has_map() ? "map" : "euclidean") + ">";
      });
}

void bind_plan(py::module_& m) {
  py::class_<polymtsp::problem::PlanTour>(m, "Tour", "One robot's closed route.")
      .def_property_readonly(
          "cities", [](const polymtsp::problem::PlanTour& t) { return t.cities; },
          "0-based input positions of the cities, in visiting order, the depot excluded")
      .def_property_readonly(
          "length", [](const polymtsp::problem::PlanTour& t) { return t.length; }, "world units")
      .def_property_readonly(
          "time", [](const polymtsp::problem::PlanTour& t) { return t.time; }, "length / the robot's speed, seconds")
      .def_property_readonly(
          "path", [](const polymtsp::problem::PlanTour& t) { return to_array(t.path); },
          "(N, 2) array: the closed collision-free polyline from the depot, map units")
      .def("__repr__", [](const polymtsp::problem::PlanTour& t) {
        return "<polymtsp.Tour " + std::to_string(t.cities.size()) + " cities, length " + std::to_string(t.length) + ">";
      });
  py::class_<PyPlan>(m, "Plan", "Routes for k robots and their measures (plan.json's fields).")
      .def_property_readonly("solver", [](const PyPlan& p) { return p.plan.solver; })
      .def_property_readonly("seed", [](const PyPlan& p) { return p.plan.seed; })
      .def_property_readonly("robots", [](const PyPlan& p) { return p.plan.robots; })
      .def_property_readonly(
          "params", [](const PyPlan& p) { return from_json(p.plan.params); }, "every parameter value used, defaults included")
      .def_property_readonly(
          "max_length", [](const PyPlan& p) { return p.plan.max_length; }, "L: the longest tour, world units")
      .def_property_readonly(
          "max_time", [](const PyPlan& p) { return p.plan.max_time; },
          "the objective: the longest route time, seconds (== max_length when every speed is 1)")
      .def_property_readonly(
          "feasible", [](const PyPlan& p) { return p.plan.feasible; }, "False when a route exceeds its robot's max_length")
      .def_property_readonly(
          "over_limit", [](const PyPlan& p) { return p.plan.over_limit; },
          "which robot is over its limit, by how much ('' if feasible)")
      .def_property_readonly(
          "total_length", [](const PyPlan& p) { return p.plan.total_length; }, "CE: sum of the tour lengths, world units")
      .def_property_readonly(
          "cq", [](const PyPlan& p) { return p.plan.cq; }, "sample std / mean of the tour lengths")
      .def_property_readonly(
          "lower_bound", [](const PyPlan& p) { return p.plan.lower_bound; }, "a lower bound on L, world units")
      .def_property_readonly(
          "time_s", [](const PyPlan& p) { return p.plan.time_s; }, "solve + path building, seconds")
      .def_property_readonly("iterations", [](const PyPlan& p) { return p.plan.iterations; })
      .def_property_readonly(
          "status", [](const PyPlan& p) { return std::string(polymtsp::solvers::status_name(p.plan.status)); },
          "'converged', 'iteration_limit' or 'time_limit'")
      .def_property_readonly(
          "valid", [](const PyPlan& p) { return p.plan.validation.ok(); }, "the validator's verdict")
      .def_property_readonly(
          "tours", [](const PyPlan& p) { return p.plan.tours; }, "one Tour per robot")
      .def(
          "to_json", [](const PyPlan& p, bool with_time) { return polymtsp::plan_json_text(*p.problem, p.plan, with_time); },
          py::arg("with_time") = false,
          "plan.json text (docs/PLAN_FORMAT.md); time_s is null unless with_time, so equal plans give equal text\n"
          "(the same text as `polymtsp solve ... --no-time --out plan.json`)")
      .def("__repr__", [](const PyPlan& p) {
        return "<polymtsp.Plan " + p.plan.solver + " k=" + std::to_string(p.plan.robots) +
               ": L = " + std::to_string(p.plan.max_length) + ">";
      });
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "polymtsp: min-max multi-robot routes in polygonal maps with obstacles (C++ core)";
  // Bad input: the library's one-line message as a ValueError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const polymtsp::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  bind_problem(m);
  bind_plan(m);
  m.def("plan", &py_plan, py::arg("problem"), py::arg("robots") = 0, py::kw_only(),
        py::arg("solver") = polymtsp::PlanRequest{}.solver, py::arg("seed") = 1, py::arg("time_limit") = py::none(),
        py::arg("params") = py::none(),
        "Plans routes for `robots` robots (polymtsp::plan): closed tours from the depot, or the Problem's fleet\n"
        "(robots 0 or its size). solver: a name from solvers();\n"
        "seed: same problem, request and seed give the same plan (without a time limit); time_limit: seconds (> 0);\n"
        "params: solver parameters by key (see solvers()), the others default. Runs without the GIL; Ctrl-C stops\n"
        "the solver and raises KeyboardInterrupt. Raises ValueError for a bad request.");
  m.def(
      "distances", [](const polymtsp::Problem& pr) { return py_distances(pr); }, py::arg("problem"),
      "(n, n) array of exact shortest collision-free distances between the input cities, world units, input\n"
      "order (as `polymtsp distances`)");
  m.def("sense", &py_sense, py::arg("map"), py::kw_only(), py::arg("range"), py::arg("robot_radius") = py::none(),
        py::arg("seed") = 1,
        "(N, 2) array of sensing locations that see all of the map's free space within `range` (world units),\n"
        "in the file's coordinates, as `polymtsp sense MAP --range D` places them (paper section 6).");
  m.def(
      "solvers", [] { return from_json(polymtsp::solvers::registry_json()); },
      "Every solver: [{name, description, reports_rings, params: [{key, type, min, max, default, unit, help, choices}]}]");
  m.attr("__version__") = POLYMTSP_PY_VERSION;
}
