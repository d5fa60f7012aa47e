#pragma once
// A folder of recorded runs that several bench processes may write at once (docs/BENCH.md,
// "Resume, shards and locking"):
//   runs-I-of-N.jsonl  one file per writer (runs.jsonl when N = 1), appended only by the process
//                      that holds an flock on it, for that process's whole life;
//   bench.lock         serialises the start-up checks of writers (held for milliseconds);
//   suite.json         the suite last run into the folder: fingerprints and run keys, so that
//                      writers refuse a conflicting suite and bench-report can count missing runs.
// A run is recorded once its line, newline included, is in a run file: a last line without its
// newline is a run being written (or torn by a kill) and counts for nobody.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "polymtsp/solvers/trace.hpp"

namespace polymtsp::bench {

/// "runs.jsonl" for a single shard, else "runs-I-of-N.jsonl".
std::string shard_file_name(int shard, int shards);

/// The run files of a folder (names runs*.jsonl), sorted by name.
std::vector<std::filesystem::path> run_files(const std::filesystem::path& dir);

/// The complete (newline-terminated, non-empty) lines of a run file. *torn is set when the file
/// ends in a line without its newline (that line is not returned); *numbers, when given, gets
/// each returned line's 1-based line number in the file (for messages).
std::vector<std::string> complete_lines(const std::filesystem::path& file, bool* torn = nullptr,
                                        std::vector<int>* numbers = nullptr);

/// A run line's "trace" field (issue 15): [[t, L], ...], t seconds on the run's clock, L the
/// longest route time (solvers/trace.hpp).
nlohmann::json trace_json(const std::vector<solvers::TracePoint>& trace);

/// The trace of run line `line` (empty when it has no "trace": lines written before traces
/// existed). Throws InputError "WHERE: trace: ..." unless it is an array of [t, L] pairs of
/// finite numbers with t >= 0 not decreasing and L > 0 strictly decreasing. `where` names the
/// file and line ("runs.jsonl:3").
std::vector<solvers::TracePoint> trace_from_json(const nlohmann::json& line, const std::string& where);

/// The "key" of a run line; nullopt when the line is not a JSON object with a string key.
std::optional<std::string> run_key(const std::string& line);

/// Keys recorded in every run file of `dir` (none when `dir` does not exist).
std::set<std::string> recorded_keys(const std::filesystem::path& dir);

/// What suite.json holds.
struct SuiteRecord {
  std::string name, source;
  std::string fingerprint;                   ///< suite_fingerprint
  std::map<std::string, std::string> cells;  ///< cell_fingerprints
  std::vector<std::string> keys;             ///< every run of the suite, in enumeration order
};

/// The folder's suite.json, if any. Throws InputError when it exists but cannot be read.
std::optional<SuiteRecord> read_suite_record(const std::filesystem::path& dir);

/// Throws InputError when another process writes shard I/N of `dir`, or a run file of another
/// shard count (whose runs overlap this shard's). Changes nothing; the ShardWriter constructor
/// checks again under bench.lock, this lets a caller refuse before slow preparations.
void refuse_other_writers(const std::filesystem::path& dir, int shard, int shards);

/// Throws InputError when `suite` may not write into `dir`: the folder records another suite
/// and a process (other than the writer of `except`) writes one of its run files, or a cell
/// (problem|solver) recorded there has other settings. Another suite that only adds cells, k or
/// trials is fine. Returns the folder's record, if any.
std::optional<SuiteRecord> refuse_other_suite(const std::filesystem::path& dir, const SuiteRecord& suite,
                                              const std::filesystem::path& except = {});

/// The one writer of shard I/N in a folder. The constructor claims the shard: it creates the
/// folder if missing and, holding bench.lock, refuses (InputError) when another process writes
/// this shard, or writes a run file of another shard count (its runs overlap this shard's), or
/// the folder records another suite, or the file system has no flock; otherwise it locks the
/// shard's file, writes suite.json if missing or another (compatible) suite, cuts a torn last line off its own file (never
/// touching another writer's) and reads the keys recorded in all run files. The destructor
/// releases the lock.
class ShardWriter {
 public:
  ShardWriter(const std::filesystem::path& dir, int shard, int shards, const SuiteRecord& suite);
  ~ShardWriter();
  ShardWriter(const ShardWriter&) = delete;
  ShardWriter& operator=(const ShardWriter&) = delete;

  const std::filesystem::path& file() const { return file_; }
  /// Keys recorded in the folder's run files when the shard was claimed.
  const std::set<std::string>& recorded() const { return recorded_; }
  /// Appends `line` (which ends in '\n'). Throws InputError naming the file and the system error
  /// (e.g. no space left); a partial line left behind is cut off by the next claim.
  void append(const std::string& line);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::set<std::string> recorded_;
};

}  // namespace polymtsp::bench
