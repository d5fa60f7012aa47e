#include "polymtsp/bench/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <set>

#include "polymtsp/bench/run_store.hpp"
#include "polymtsp/bench/time_to_target.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/viz/chart.hpp"
#include "polymtsp/viz/plan_scene.hpp"
#include "polymtsp/viz/render.hpp"

namespace polymtsp::bench {

namespace fs = std::filesystem;

namespace {

struct Run {
  nlohmann::json j;
  std::string key, problem, set, solver;
  std::string where;  ///< "file:line" of the line (messages)
  int k = 0, n = 0, trial = 0;
  double L = 0, CE = 0, CQ = 0, T = 0;  ///< T = time_s + prep_s
  double time_s = 0, prep_s = 0;
  double max_time = 0;  ///< the fleet objective, seconds (L for lines written before fleets)
  bool valid = false;
  bool feasible = true;  ///< within every robot's max_length
  bool fleet = false;    ///< the problem states its fleet (the line has "fleet")
  /// The improvement trace (run_store.hpp trace_from_json); has_trace false for lines written
  /// before traces existed, which the time-to-target output leaves out.
  bool has_trace = false;
  std::vector<solvers::TracePoint> trace;
};

using RunList = std::vector<const Run*>;

double mean(const std::vector<double>& v) { return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream out(p);
  if (!out) throw InputError(fmt::format("{}: cannot write", p.string()));
  out << s;
}

std::string fmt_num(double v, const char* spec = "{:.2f}") { return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : "–"; }

// Problem names are checked by the suite reader, but run files are data: whatever a line says, a
// picture's name stays inside the report folder (no '/'; "best_" keeps it from being "..").
std::string file_name_part(std::string name) {
  for (char& c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '+' ||
          c == '.'))
      c = '_';
  return name;
}

// One run line; nullopt when it is malformed (run files are data: a hand-edited or corrupted line
// is counted and skipped, never a crash or a bad float cast).
std::optional<Run> parse_run(const std::string& line) {
  Run r;
  try {
    r.j = nlohmann::json::parse(line);
    r.key = r.j.at("key");
    r.problem = r.j.at("problem");
    r.set = r.j.value("set", "");
    r.solver = r.j.at("solver");
    r.k = json_int(r.j.at("k"), "k", 1, std::numeric_limits<int>::max());
    r.n = json_int(r.j.at("n"), "n", 0, std::numeric_limits<int>::max());
    r.trial = r.j.contains("trial") ? json_int(r.j["trial"], "trial", 0, std::numeric_limits<int>::max()) : 0;
    r.valid = r.j.value("valid", false);
    r.fleet = r.j.contains("fleet");
    r.feasible = r.j.value("feasible", true);
    if (r.valid) {
      r.L = r.j.at("L");
      r.CE = r.j.at("CE");
      r.CQ = r.j.at("CQ");
      r.time_s = r.j.at("time_s").get<double>();
      r.prep_s = r.j.value("prep_s", 0.0);
      r.T = r.time_s + r.prep_s;
      r.max_time = r.j.value("max_time", r.L);
    }
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return r;
}

// The figures of a valid run, which every table and picture reads: a line that parses but holds
// a negative or non-finite one is refused, naming it, like a bad trace (it would turn the means,
// the best-known column and the PDM into nonsense: L = -5 gave PDM -1534.7).
void check_run_values(const Run& r) {
  if (!r.valid) return;
  const std::pair<const char*, double> figures[] = {{"L", r.L},           {"CE", r.CE},         {"CQ", r.CQ},
                                                    {"time_s", r.time_s}, {"prep_s", r.prep_s}, {"max_time", r.max_time}};
  for (const auto& [name, v] : figures)
    if (!(std::isfinite(v) && v >= 0))
      throw InputError(fmt::format("{}: {} must be a finite number >= 0, got {}", r.where, name, v));
  if (r.CE < r.L * (1 - 1e-9))
    throw InputError(fmt::format("{}: CE {} (the total length) is below L {} (the longest tour)", r.where, r.CE, r.L));
}

// Every run of the folders, each key once (the first file it is found in wins), with what the
// report says about them: hosts, versions, and the completeness counts in `sum`.
struct RunSet {
  std::vector<Run> runs;
  std::vector<Run> repeats;  // lines of keys already read (not counted; checked by check_same_problem)
  std::set<std::string> hosts, versions;
};

RunSet read_runs(const std::vector<std::string>& dirs, ReportSummary& sum) {
  RunSet rs;
  std::set<std::string> expected;  // run keys of the suites recorded in the folders
  std::vector<std::string> expected_order;
  std::map<std::string, std::string> file_of;  // key -> run file it was first found in
  for (const auto& d : dirs) {
    if (!fs::is_directory(d)) throw InputError(fmt::format("{}: not a folder of runs", d));
    if (const auto rec = read_suite_record(d)) {
      for (const auto& k : rec->keys)
        if (expected.insert(k).second) expected_order.push_back(k);
    } else {
      sum.unrecorded_dirs.push_back(d);
    }
    for (const auto& f : run_files(d)) {
      bool torn = false;
      std::vector<int> numbers;
      const std::vector<std::string> lines = complete_lines(f, &torn, &numbers);
      for (size_t i = 0; i < lines.size(); ++i) {
        std::optional<Run> r = parse_run(lines[i]);
        if (!r) {
          ++sum.malformed_lines;
          continue;
        }
        // A line that parses but holds a bad trace is refused, not skipped: its run would
        // silently drop out of (or distort) the time-to-target curves.
        r->has_trace = r->j.contains("trace");
        r->where = fmt::format("{}:{}", f.string(), numbers[i]);
        r->trace = trace_from_json(r->j, r->where);
        check_run_values(*r);
        if (!file_of.emplace(r->key, f.string()).second) {  // recorded twice: keep the first
          if (sum.duplicates++ == 0) sum.first_duplicate = fmt::format("{} in {} and {}", r->key, file_of[r->key], f.string());
          rs.repeats.push_back(std::move(*r));
          continue;
        }
        rs.hosts.insert(r->j.value("host", "?"));
        rs.versions.insert(r->j.value("version", "?"));
        rs.runs.push_back(std::move(*r));
      }
      sum.malformed_lines += torn;  // a run being written, or torn by a kill
    }
  }
  sum.expected = static_cast<int>(expected.size());
  for (const auto& k : expected_order)
    if (!file_of.count(k) && sum.missing++ == 0) sum.first_missing = k;
  return rs;
}

// The runs arranged for the tables: problems and solvers in order of first appearance, k
// ascending, and the valid runs per (problem, k) and solver.
struct Groups {
  std::vector<std::string> problems, solvers;
  std::vector<int> ks;
  std::map<std::pair<std::string, int>, std::map<std::string, RunList>> valid;
  std::map<std::string, int> n_of;
  std::map<std::string, std::string> set_of;

  bool has(const std::string& p, int k) const { return valid.count({p, k}) > 0; }
  /// Valid runs of (problem, k); has(p, k) must hold.
  const std::map<std::string, RunList>& cell(const std::string& p, int k) const { return valid.at({p, k}); }
  /// Valid runs of (problem, k, solver); empty if none.
  const RunList& runs(const std::string& p, int k, const std::string& s) const {
    static const RunList none;
    const auto c = valid.find({p, k});
    if (c == valid.end()) return none;
    const auto it = c->second.find(s);
    return it == c->second.end() ? none : it->second;
  }
};

// Runs that share a problem name must describe the same problem: the tables, the best-known
// column and the time-to-target reference read one run per problem (and k) for it. Folders of
// different suites that reuse a name would otherwise be merged silently, and a run key holds no
// suite, so their runs may even share keys: the repeated lines are compared too. Values compare
// as JSON (1 equals 1.0; a fleet as written in the suite).
void check_same_problem(const RunSet& rs) {
  std::map<std::string, const Run*> first;                    // problem -> its first run
  std::map<std::pair<std::string, int>, const Run*> first_k;  // (problem, k) -> its first run
  auto refuse = [](const Run& a, const Run& b, const char* field, const std::string& va, const std::string& vb) {
    throw InputError(
        fmt::format("runs of problem '{}' disagree on {}: {} in run {} at {}, {} in run {} at {} (folders of "
                    "different suites merged?)",
                    a.problem, field, va, a.key, a.where, vb, b.key, b.where));
  };
  const nlohmann::json none;
  auto field = [&](const Run& r, const char* key) -> const nlohmann::json& { return r.j.contains(key) ? r.j[key] : none; };
  auto text = [](const nlohmann::json& v) { return v.is_null() ? std::string("none") : v.dump(); };
  auto check = [&](const Run& r) {
    const Run& a = *first.try_emplace(r.problem, &r).first->second;
    if (a.n != r.n) refuse(a, r, "n", std::to_string(a.n), std::to_string(r.n));
    if (a.set != r.set) refuse(a, r, "set", "'" + a.set + "'", "'" + r.set + "'");
    if (field(a, "fleet") != field(r, "fleet")) refuse(a, r, "fleet", text(field(a, "fleet")), text(field(r, "fleet")));
    const Run& b = *first_k.try_emplace({r.problem, r.k}, &r).first->second;
    if (field(b, "best_known") != field(r, "best_known"))
      refuse(b, r, "best_known", text(field(b, "best_known")), text(field(r, "best_known")));
  };
  for (const auto& r : rs.runs) check(r);
  for (const auto& r : rs.repeats) check(r);
}

Groups group_runs(const std::vector<Run>& runs, ReportSummary& sum) {
  Groups g;
  for (const auto& r : runs) {
    if (std::find(g.problems.begin(), g.problems.end(), r.problem) == g.problems.end()) g.problems.push_back(r.problem);
    if (std::find(g.solvers.begin(), g.solvers.end(), r.solver) == g.solvers.end()) g.solvers.push_back(r.solver);
    if (std::find(g.ks.begin(), g.ks.end(), r.k) == g.ks.end()) g.ks.push_back(r.k);
    sum.invalid += !r.valid;
  }
  std::sort(g.ks.begin(), g.ks.end());
  sum.runs = static_cast<int>(runs.size());
  sum.problems = static_cast<int>(g.problems.size());
  for (const auto& r : runs) {
    g.n_of[r.problem] = r.n;
    g.set_of[r.problem] = r.set;
    if (r.valid) g.valid[{r.problem, r.k}][r.solver].push_back(&r);
  }
  return g;
}

// Whether run a is better than run b by the planner's objective: feasible before over a battery
// limit (issue 14; runs without a fleet are all feasible), then the shorter longest route time
// (max_time is L for runs without a fleet), then the smaller L.
bool better(const Run& a, const Run& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.max_time != b.max_time) return a.max_time < b.max_time;
  return a.L < b.L;
}

// The best run by `better` (the first of equals; null when none).
const Run* best_of(const RunList& v) {
  const Run* best = nullptr;
  for (const Run* r : v)
    if (!best || better(*r, *best)) best = r;
  return best;
}

// The same over all solvers of a (problem, k) cell.
const Run* best_run(const std::map<std::string, RunList>& cell) {
  const Run* best = nullptr;
  for (const auto& [s, v] : cell)
    if (const Run* r = best_of(v); r && (!best || better(*r, *best))) best = r;
  return best;
}

// L_REF of Tables 5/6: the best L of any solver for the problem and k (of a feasible run when
// there is one).
double lref(const Groups& g, const std::string& p, int k) {
  const Run* best = best_run(g.cell(p, k));
  if (!best) return INFINITY;
  // With speeds that differ between robots the fastest plan need not have the shortest L: the
  // reference is the smallest L among the runs as feasible as the best one.
  double ref = best->L;
  for (const auto& [s, v] : g.cell(p, k))
    for (const Run* r : v)
      if (r->feasible == best->feasible) ref = std::min(ref, r->L);
  return ref;
}

std::string report_header(const ReportSummary& sum, const RunSet& rs) {
  std::string md = fmt::format(
      "# polymtsp benchmark report\n\n{} runs ({} invalid, {} malformed lines skipped) over {} problems; hosts: {}; versions: "
      "{}.\n\n",
      sum.runs, sum.invalid, sum.malformed_lines, sum.problems, fmt::join(rs.hosts, ", "), fmt::join(rs.versions, ", "));
  if (sum.expected > 0)
    md += fmt::format("Completeness: {} of the {} runs of the recorded suite are present{}.\n\n", sum.expected - sum.missing,
                      sum.expected, sum.missing ? fmt::format(" ({} missing, first: {})", sum.missing, sum.first_missing) : "");
  if (sum.duplicates)
    md += fmt::format(
        "{} runs are recorded more than once (first: {}); each is counted once, from the first file it is found in.\n\n",
        sum.duplicates, sum.first_duplicate);
  md += "Times T are mean seconds per run, solve plus the problem's preprocessing (as in the paper). ";
  md +=
      "L_REF is the best longest tour found by any solver for the problem and k; PDM/PDB are the percentage deviations of the "
      "mean/best L from it.\n\n";
  return md;
}

// Tables 5/6 (paper §6): per k, one row per problem with PDM, PDB and T of every solver against
// L_REF. Appends to `md` and `csv` (per_problem.csv).
void per_problem_tables(const Groups& g, std::string& md, std::string& csv) {
  for (int k : g.ks) {
    md += fmt::format("## k = {} (Tables 5/6 style)\n\n| problem | n | L_REF |", k);
    for (const auto& s : g.solvers) md += fmt::format(" {} PDM | PDB | T [s] |", s);
    md += "\n|---|---|---|";
    for (size_t i = 0; i < g.solvers.size(); ++i) md += "---|---|---|";
    md += "\n";
    for (const auto& p : g.problems) {
      if (!g.has(p, k)) continue;
      const double ref = lref(g, p, k);
      md += fmt::format("| {} | {} | {} |", p, g.n_of.at(p), fmt_num(ref, "{:.3f}"));
      for (const auto& s : g.solvers) {
        const auto& v = g.runs(p, k, s);
        if (v.empty()) {
          md += " – | – | – |";
          continue;
        }
        std::vector<double> Ls, Ts, CQs, CEs;
        for (const Run* r : v) {
          Ls.push_back(r->L);
          Ts.push_back(r->T);
          CQs.push_back(r->CQ);
          CEs.push_back(r->CE);
        }
        const double pdm = (mean(Ls) - ref) / ref * 100, pdb = (*std::min_element(Ls.begin(), Ls.end()) - ref) / ref * 100;
        md += fmt::format(" {} | {} | {} |", fmt_num(pdm), fmt_num(pdb), fmt_num(mean(Ts), "{:.3f}"));
        csv += fmt::format("{},{},{},{},{},{},{:.10g},{:.10g},{:.10g},{:.6f},{:.6f},{:.6f},{:.10g},{:.6f}\n", p, g.set_of.at(p),
                           g.n_of.at(p), k, s, v.size(), ref, mean(Ls), *std::min_element(Ls.begin(), Ls.end()), pdm, pdb,
                           mean(CQs), mean(CEs), mean(Ts));
      }
      md += "\n";
    }
    md += "\n";
  }
}

// The reference solution of Tables 3/4 for one (problem, k): the best GENIUS-quality solution if
// that solver ran on the problem (as in the paper), else the best of all solvers.
const Run* aggregate_reference(const std::map<std::string, RunList>& cell) {
  const auto gq = cell.find("genius-quality");
  if (gq != cell.end() && !gq->second.empty()) return best_of(gq->second);
  return best_run(cell);
}

// Mean time of som-nm on one (problem, k), the TR denominator; NaN when som-nm did not run.
double som_nm_time(const std::map<std::string, RunList>& cell) {
  const auto it = cell.find("som-nm");
  if (it == cell.end() || it->second.empty()) return NAN;
  std::vector<double> t;
  for (const Run* r : it->second) t.push_back(r->T);
  return mean(t);
}

// Tables 3/4 (paper §6.1): per problem set and k, LR, CQ, CER and TR of every solver. Appends
// to `md` and `acsv` (aggregates.csv).
void aggregate_tables(const Groups& g, std::string& md, std::string& acsv) {
  std::set<std::string> sets;
  for (const auto& p : g.problems) sets.insert(g.set_of.at(p));
  md +=
      "## Aggregates per problem set (Tables 3/4 style)\n\nLR = mean L / L_REF with L_REF the best genius-quality solution when "
      "genius-quality ran on the problem, else the best of all; CER = CE / CE of that reference solution; TR = time / mean time "
      "of som-nm on the same problem.\n\n";
  for (const auto& st : sets) {
    md += fmt::format("### set '{}'\n\n| k | solver | runs | LR | CQ | CER | TR |\n|---|---|---|---|---|---|---|\n",
                      st.empty() ? "(none)" : st);
    for (int k : g.ks)
      for (const auto& s : g.solvers) {
        std::vector<double> lr, cq, cer, tr;
        for (const auto& p : g.problems) {
          if (g.set_of.at(p) != st || !g.has(p, k)) continue;
          const Run* ref = aggregate_reference(g.cell(p, k));
          if (!ref) continue;
          const double tnm = som_nm_time(g.cell(p, k));
          for (const Run* r : g.runs(p, k, s)) {
            lr.push_back(r->L / ref->L);
            cq.push_back(r->CQ);
            cer.push_back(r->CE / ref->CE);
            if (std::isfinite(tnm)) tr.push_back(r->T / tnm);
          }
        }
        if (lr.empty()) continue;
        double sd = 0;
        const double m = mean(lr);
        for (double x : lr) sd += (x - m) * (x - m);
        sd = lr.size() > 1 ? std::sqrt(sd / (lr.size() - 1)) : 0;
        md += fmt::format("| {} | {} | {} | {} ± {} | {} | {} | {} |\n", k, s, lr.size(), fmt_num(m), fmt_num(sd),
                          fmt_num(mean(cq), "{:.3f}"), fmt_num(mean(cer)), fmt_num(mean(tr)));
        acsv += fmt::format("{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", st, k, s, lr.size(), m, sd, mean(cq), mean(cer),
                            mean(tr));
      }
    md += "\n";
  }
}

// PDM/PDB against the best-known values the run lines carry (Euclidean instances); empty when
// no run has one.
std::string best_known_table(const Groups& g) {
  bool any_bk = false;
  std::string bk =
      "## Against best-known values\n\n| problem | k | best known | solver | runs | PDM | PDB | mean T [s] "
      "|\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : g.problems)
    for (int k : g.ks) {
      if (!g.has(p, k)) continue;
      for (const auto& s : g.solvers) {
        const auto& v = g.runs(p, k, s);
        if (v.empty() || !v.front()->j.contains("best_known")) continue;
        any_bk = true;
        const double ref = v.front()->j["best_known"];
        std::vector<double> Ls, Ts;
        for (const Run* r : v) {
          Ls.push_back(r->L);
          Ts.push_back(r->T);
        }
        bk += fmt::format("| {} | {} | {:.2f} | {} | {} | {} | {} | {} |\n", p, k, ref, s, v.size(),
                          fmt_num((mean(Ls) - ref) / ref * 100),
                          fmt_num((*std::min_element(Ls.begin(), Ls.end()) - ref) / ref * 100), fmt_num(mean(Ts), "{:.3f}"));
      }
    }
  return any_bk ? bk + "\n" : std::string();
}

// Problems with a fleet (issue 14): per problem and solver the share of valid runs that kept
// every robot within its max_length, the longest route time over all valid runs (mean) and over
// the feasible ones (best), L and the time per run. Empty when no run has a fleet.
std::string fleet_table(const Groups& g) {
  std::string md;
  for (const auto& p : g.problems)
    for (int k : g.ks)
      for (const auto& s : g.solvers) {
        const auto& v = g.runs(p, k, s);
        if (v.empty() || !v.front()->fleet) continue;
        std::vector<double> times, feasible_times, Ls, Ts;
        for (const Run* r : v) {
          times.push_back(r->max_time);
          if (r->feasible) feasible_times.push_back(r->max_time);
          Ls.push_back(r->L);
          Ts.push_back(r->T);
        }
        const double best = feasible_times.empty() ? NAN : *std::min_element(feasible_times.begin(), feasible_times.end());
        md += fmt::format("| {} | {} | {} | {} | {} % | {} | {} | {} | {} |\n", p, k, s, v.size(),
                          fmt_num(100.0 * feasible_times.size() / v.size(), "{:.0f}"), fmt_num(mean(times), "{:.3f}"),
                          fmt_num(best, "{:.3f}"), fmt_num(mean(Ls), "{:.3f}"), fmt_num(mean(Ts), "{:.3f}"));
      }
  if (md.empty()) return md;
  return "## Fleet problems (issue 14)\n\nfeasible = share of the valid runs whose every route is within its robot's "
         "max_length; max_time = the longest route time (length / speed, s), mean over the valid runs and best over the "
         "feasible ones; L = the longest route length; T = mean seconds per run (solve + preprocessing).\n\n"
         "| problem | k | solver | runs | feasible | mean max_time | best feasible max_time | mean L | T [s] |\n"
         "|---|---|---|---|---|---|---|---|---|\n" +
         md + "\n";
}

// Figure 8: mean time against n per solver, for k = 3 if present (else the smallest k), as
// time_vs_n.svg and .png. Returns the report's section.
std::string time_chart(const Groups& g, const fs::path& out) {
  const int kf = std::find(g.ks.begin(), g.ks.end(), 3) != g.ks.end() ? 3 : g.ks.front();
  viz::ChartSpec chart;
  chart.title = fmt::format("mean time per run against n (k = {})", kf);
  chart.x_label = "cities n";
  chart.y_label = "time [s]";
  for (const auto& s : g.solvers) {
    viz::Series se;
    se.label = s;
    for (const auto& p : g.problems) {
      const auto& v = g.runs(p, kf, s);
      if (v.empty()) continue;
      std::vector<double> t;
      for (const Run* r : v) t.push_back(r->T);
      se.points.emplace_back(g.n_of.at(p), mean(t));
    }
    std::sort(se.points.begin(), se.points.end());
    if (!se.points.empty()) chart.series.push_back(se);
  }
  viz::render_chart(chart, (out / "time_vs_n.svg").string(), viz::ImageFormat::Svg);
  viz::render_chart(chart, (out / "time_vs_n.png").string(), viz::ImageFormat::Png);
  return "## Time against problem size (Figure 8 style)\n\n![time vs n](time_vs_n.png)\n\n";
}

// The valid runs that carry a trace, as the time-to-target computation takes them; best-known
// values only for runs without a fleet (they are lengths L, the objective only when speeds are 1).
std::vector<TraceRun> trace_runs(const std::vector<Run>& runs) {
  std::vector<TraceRun> out;
  for (const auto& r : runs) {
    if (!r.valid || !r.has_trace) continue;
    TraceRun t{r.problem, r.solver, r.k, r.trial, std::nullopt, r.trace};
    if (!r.fleet && r.j.contains("best_known") && r.j["best_known"].is_number()) t.best_known = r.j["best_known"].get<double>();
    out.push_back(std::move(t));
  }
  return out;
}

// The chart of one target: per solver, the fraction of its runs that reached it by time t, a
// step curve from the earliest time any run reached it to the latest end of a trace (t_end).
viz::ChartSpec target_chart(const std::vector<TargetEcdf>& ecdfs, double percent, double t_end) {
  viz::ChartSpec chart;
  chart.title = fmt::format("runs within {:g} % of the reference by time t", percent);
  chart.x_label = "time t since the solve started [s] (log)";
  chart.y_label = "fraction of runs";
  chart.log_x = true;
  chart.log_y = false;
  chart.markers = false;
  chart.y_min = 0;
  chart.y_max = 1;
  double t_lo = t_end;
  for (const auto& e : ecdfs)
    if (!e.times.empty()) t_lo = std::min(t_lo, e.times.front());
  t_lo = std::max(t_lo, 1e-6);  // a log axis has no 0
  for (const auto& e : ecdfs) {
    viz::Series se;
    se.label = e.solver;
    se.points.emplace_back(t_lo, 0.0);
    for (size_t i = 0; i < e.times.size(); ++i) {
      const double t = std::max(e.times[i], t_lo);
      se.points.emplace_back(t, static_cast<double>(i) / e.runs);
      se.points.emplace_back(t, static_cast<double>(i + 1) / e.runs);
    }
    se.points.emplace_back(std::max(t_end, t_lo), static_cast<double>(e.times.size()) / e.runs);
    chart.series.push_back(std::move(se));
  }
  return chart;
}

// The time by which half of the runs had reached the target ("–" when fewer than half did).
std::string median_time(const TargetEcdf& e) {
  const size_t half = static_cast<size_t>(e.runs + 1) / 2;
  return half >= 1 && e.times.size() >= half ? fmt::format("{:.3f}", e.times[half - 1]) : "–";
}

// Time to target (issue 15 item 5): time_to_target.csv (one row per run and target) and per
// target time_to_target_<P>pct.svg/.png. Returns the section; empty when no valid run has a trace.
std::string time_to_target_section(const std::vector<Run>& runs, const fs::path& out) {
  const std::vector<TraceRun> tr = trace_runs(runs);
  const std::vector<TargetTime> rows = time_to_target(tr, kTargetPercents);
  if (rows.empty()) return "";
  write_text(out / "time_to_target.csv", time_to_target_csv(rows));
  double t_end = 0;
  for (const auto& r : tr)
    if (!r.trace.empty()) t_end = std::max(t_end, r.trace.back().t);
  std::string md =
      "## Time to target\n\nPer problem and k the reference is its best-known value when the runs carry one, else the best "
      "longest route time any run reached; a run reaches target P % when its improvement trace first gets to reference x (1 + "
      "P / 100). Times are seconds since the solve started (preprocessing excluded). Runs without a trace (recorded before "
      "traces existed) are left out. Per-run times: time_to_target.csv.\n\n"
      "| target | solver | runs | reached | median time [s] |\n|---|---|---|---|---|\n";
  std::string pictures;
  for (double pct : kTargetPercents) {
    const std::vector<TargetEcdf> ecdfs = target_ecdfs(rows, pct);
    for (const auto& e : ecdfs)
      md += fmt::format("| {:g} % | {} | {} | {} | {} |\n", pct, e.solver, e.runs, e.times.size(), median_time(e));
    const std::string name = fmt::format("time_to_target_{:g}pct", pct);
    const viz::ChartSpec chart = target_chart(ecdfs, pct, t_end);
    viz::render_chart(chart, (out / (name + ".svg")).string(), viz::ImageFormat::Svg);
    viz::render_chart(chart, (out / (name + ".png")).string(), viz::ImageFormat::Png);
    pictures += fmt::format("![time to {:g} %]({}.png)\n\n", pct, name);
  }
  return md + "\n" + pictures;
}

// The problem a run line was solved on, rebuilt from its file with the line's robot radius and
// depot rule (the preprocessing runs again). The pictures draw city paths only: no node queries.
problem::Problem load_run_problem(const Run& run) {
  problem::ProblemOptions po;
  po.node_queries = [](int) { return false; };
  po.robot_radius = run.j.value("robot_radius", 0.0);
  const std::string depot = run.j.value("depot_rule", "");
  if (!depot.empty()) problem::parse_depot(depot, po);
  if (run.j.contains("fleet")) po.fleet = problem::fleet_from_document(run.j["fleet"], run.key + ": fleet");
  return io::load_problem(run.j.at("problem_file"), po);
}

// The run line's tours (input city indices) as oracle city ids of `pr`.
std::vector<std::vector<int>> oracle_tours(const problem::Problem& pr, const nlohmann::json& line_tours) {
  const int last_city = static_cast<int>(pr.input_cities().size()) - 1;
  std::vector<std::vector<int>> tours;
  for (const auto& t : line_tours) {
    std::vector<int> ids;
    for (const auto& c : t) ids.push_back(pr.oracle_index(json_int(c, "tour city", 0, last_city)));
    tours.push_back(ids);
  }
  return tours;
}

// Draws run `best` of problem p with k robots as `name` (Figure 7 style: paths, lengths, L, CE, CQ).
void render_best(const problem::Problem& pr, const Run& best, const std::string& p, int k, const fs::path& file) {
  const auto sol = problem::build_solution(pr, oracle_tours(pr, best.j["tours"]));
  viz::render_scene(viz::plan_scene(pr, sol, fmt::format("{} k={} {}", p, k, best.solver)), file.string(), viz::ImageFormat::Png,
                    900);
}

// Figure 7: a picture of the best solution per problem and k (each problem preprocessed once, for
// its first picture). A problem that no longer loads gets a note instead. Returns the section.
std::string best_pictures(const Groups& g, const fs::path& out) {
  std::string md = "## Best solutions (Figure 7 style)\n\n";
  for (const auto& p : g.problems) {
    std::unique_ptr<problem::Problem> pr;
    for (int k : g.ks) {
      if (!g.has(p, k)) continue;
      const Run* best = best_run(g.cell(p, k));
      if (!best || !best->j.contains("tours")) continue;
      try {
        if (!pr) pr = std::make_unique<problem::Problem>(load_run_problem(*best));
        const std::string name = fmt::format("best_{}_k{}.png", file_name_part(p), k);
        render_best(*pr, *best, p, k, out / name);
        md += fmt::format("**{} k={}** ({}, L = {:.3f}): ![{}]({})\n\n", p, k, best->solver, best->L, name, name);
      } catch (const InputError& e) {
        md += fmt::format("(no picture for {} k={}: {})\n\n", p, k, e.what());
      }
    }
  }
  return md;
}

std::string invalid_runs(const std::vector<Run>& runs) {
  std::string md = "## Invalid runs\n\n";
  for (const auto& r : runs)
    if (!r.valid) md += fmt::format("- {}: {}\n", r.key, r.j.value("validation", std::string("?")));
  return md;
}

}  // namespace

ReportSummary write_report(const ReportOptions& opt) {
  ReportSummary sum;
  const RunSet rs = read_runs(opt.dirs, sum);
  if (rs.runs.empty()) throw InputError("no runs found in the given folders");
  check_same_problem(rs);  // may refuse the runs: before the report folder is made
  const Groups g = group_runs(rs.runs, sum);
  const fs::path out(opt.out);
  fs::create_directories(out);
  std::string md = report_header(sum, rs);
  std::string csv = "problem,set,n,k,solver,trials,L_REF,mean_L,best_L,PDM,PDB,mean_CQ,mean_CE,mean_T\n";
  per_problem_tables(g, md, csv);
  write_text(out / "per_problem.csv", csv);
  std::string acsv = "set,k,solver,runs,LR,LR_sd,CQ,CER,TR\n";
  aggregate_tables(g, md, acsv);
  write_text(out / "aggregates.csv", acsv);
  md += best_known_table(g);
  md += fleet_table(g);
  md += time_chart(g, out);
  md += time_to_target_section(rs.runs, out);
  if (opt.pictures) md += best_pictures(g, out);
  if (sum.invalid > 0) md += invalid_runs(rs.runs);
  sum.markdown_path = (out / "REPORT.md").string();
  write_text(sum.markdown_path, md);
  return sum;
}

}  // namespace polymtsp::bench
