#include "polymtsp/solvers/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/solvers/genius/genius_solver.hpp"
#include "polymtsp/solvers/hgs/hgs_solver.hpp"
#include "polymtsp/solvers/hybrid/som_genius.hpp"
#include "polymtsp/solvers/som/som_solver.hpp"

namespace polymtsp::solvers {

const std::vector<SolverInfo>& registry() {
  // One row per solver (order: the paper's SOM variants, GENIUS, then what goes beyond the paper).
  static const std::vector<SolverInfo> table = {
      som::describe_som_cc(),           som::describe_som_nm(), genius::describe_genius_fast(), genius::describe_genius_quality(),
      hybrid::describe_som_cc_genius(), hgs::describe_hgs(),
  };
  return table;
}

bool always_node_queries(const ParamValues&, int) { return true; }

bool any_node_queries(const std::vector<std::pair<std::string, nlohmann::json>>& runs, int goals) {
  return std::any_of(runs.begin(), runs.end(), [&](const auto& run) {
    const SolverInfo& s = find_solver(run.first);
    return s.asks_node_queries(resolve_params(s, run.second), goals);
  });
}

std::string solver_names() {
  std::vector<std::string> names;
  for (const auto& s : registry()) names.push_back(s.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

const SolverInfo& find_solver(const std::string& name) {
  for (const auto& s : registry())
    if (s.name == name) return s;
  throw InputError(fmt::format("unknown solver '{}' (available: {})", name, solver_names()));
}

const ParamSpec* find_param(const SolverInfo& solver, const std::string& key) {
  for (const auto& p : solver.params)
    if (p.key == key) return &p;
  return nullptr;
}

namespace {

// A given value checked against its spec (messages name the parameter, never a CLI flag).
nlohmann::json checked_value(const ParamSpec& p, const nlohmann::json& v) {
  const std::string what = fmt::format("solver parameter {}", p.key);
  switch (p.type) {
    case ParamType::Integer:
      return json_int(v, what, static_cast<int>(p.min), static_cast<int>(p.max));
    case ParamType::Real: {
      const double x = json_number(v, what);
      if (x < p.min || x > p.max) throw InputError(fmt::format("{} must be in [{}, {}], got {}", what, p.min, p.max, x));
      return x;
    }
    case ParamType::Choice:
      if (v.is_string() && std::find(p.choices.begin(), p.choices.end(), v.get<std::string>()) != p.choices.end()) return v;
      throw InputError(fmt::format("unknown {} {} ({})", p.key, json_describe(v), fmt::join(p.choices, " or ")));
  }
  return v;
}

const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::Integer:
      return "integer";
    case ParamType::Real:
      return "real";
    case ParamType::Choice:
      return "choice";
  }
  return "?";
}

}  // namespace

ParamValues resolve_params(const SolverInfo& solver, const nlohmann::json& given) {
  if (!given.is_object()) throw InputError(fmt::format("parameters of solver {} must be a JSON object", solver.name));
  for (auto it = given.begin(); it != given.end(); ++it)
    if (!find_param(solver, it.key()))
      throw InputError(fmt::format("parameter '{}' does not apply to solver {}", it.key(), solver.name));
  ParamValues out;
  for (const auto& p : solver.params)
    out.values_[p.key] = given.contains(p.key) ? checked_value(p, given[p.key]) : p.default_value;
  return out;
}

const nlohmann::json& ParamValues::at(const std::string& key) const {
  // A solver asking for a key its own schema lacks is a programming error, not bad input.
  if (!values_.contains(key)) throw std::logic_error("solver parameter '" + key + "' is not in the solver's schema");
  return values_[key];
}
int ParamValues::integer(const std::string& key) const { return at(key).get<int>(); }
double ParamValues::real(const std::string& key) const { return at(key).get<double>(); }
const std::string& ParamValues::choice(const std::string& key) const { return at(key).get_ref<const std::string&>(); }

nlohmann::json registry_json() {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& s : registry()) {
    nlohmann::json params = nlohmann::json::array();
    for (const auto& p : s.params) {
      nlohmann::json j = {
          {"key", p.key}, {"type", type_name(p.type)}, {"default", p.default_value}, {"unit", p.unit}, {"help", p.help}};
      if (p.type == ParamType::Choice) {
        j["choices"] = p.choices;
      } else if (p.type == ParamType::Integer) {
        j["min"] = static_cast<long long>(p.min);
        j["max"] = static_cast<long long>(p.max);
      } else {
        j["min"] = p.min;
        j["max"] = p.max;
      }
      params.push_back(std::move(j));
    }
    all.push_back({{"name", s.name}, {"description", s.description}, {"reports_rings", s.reports_rings}, {"params", params}});
  }
  return all;
}

int goal_count(const SolverContext& ctx) { return ctx.goals >= 0 ? ctx.goals : ctx.oracle.city_count() - 1; }

std::vector<RobotSpec> fleet_of(const SolverContext& ctx) { return ctx.fleet ? *ctx.fleet : uniform_fleet(ctx.robots); }

}  // namespace polymtsp::solvers
