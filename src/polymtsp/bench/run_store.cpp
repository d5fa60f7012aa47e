#include "polymtsp/bench/run_store.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/problem/json_fields.hpp"

namespace polymtsp::bench {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLockName = "bench.lock";
constexpr const char* kSuiteRecordName = "suite.json";
constexpr const char* kSuiteRecordFormat = "polymtsp-suite-record/1";

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read", file.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// flock(2), retried when a signal interrupts it; 0 or the errno.
int flock_retry(int fd, int op) {
  while (::flock(fd, op) != 0)
    if (errno != EINTR) return errno;
  return 0;
}

int open_or_throw(const fs::path& file, int flags) {
  const int fd = ::open(file.c_str(), flags | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(fmt::format("{}: cannot open ({})", file.string(), errno_text(errno)));
  return fd;
}

[[noreturn]] void throw_no_flock(const fs::path& file, int err) {
  throw InputError(fmt::format(
      "{}: cannot lock ({}): shards sharing a folder need a file system with flock; give each shard its own --out and "
      "merge the folders with bench-report",
      file.string(), errno_text(err)));
}

// bench.lock, held exclusively while a writer checks the folder and claims its shard.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) : path_(dir / kLockName), fd_(open_or_throw(path_, O_RDWR | O_CREAT)) {
    if (const int err = flock_retry(fd_, LOCK_EX)) {
      ::close(fd_);
      throw_no_flock(path_, err);
    }
  }
  ~FolderLock() { ::close(fd_); }  // closing releases the lock
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  fs::path path_;
  int fd_;
};

// Whether some process holds the writer's lock on a run file (tested with a shared lock, which
// conflicts only with a writer's exclusive one).
bool being_written(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;  // vanished or unreadable: nobody we can wait for
  const int err = flock_retry(fd, LOCK_SH | LOCK_NB);
  ::close(fd);
  return err == EWOULDBLOCK;
}

// N of a file named runs-I-of-N.jsonl (1 for runs.jsonl); 0 for other run file names.
int shard_count_of(const std::string& name) {
  if (name == "runs.jsonl") return 1;
  const std::string_view s(name);
  if (s.substr(0, 5) != "runs-") return 0;
  int i = 0, n = 0;
  const char* p = s.data() + 5;
  const char* const end = s.data() + s.size();
  auto r1 = std::from_chars(p, end, i);
  if (r1.ec != std::errc() || std::string_view(r1.ptr, end - r1.ptr).substr(0, 4) != "-of-") return 0;
  auto r2 = std::from_chars(r1.ptr + 4, end, n);
  if (r2.ec != std::errc() || std::string_view(r2.ptr, end - r2.ptr) != ".jsonl") return 0;
  return n;
}

[[noreturn]] void throw_shard_busy(const fs::path& file, int shard, int shards) {
  throw InputError(
      fmt::format("{}: another bench process is writing shard {}/{} into this folder; wait for it to end, then use --resume",
                  file.string(), shard, shards));
}

void write_suite_record(const fs::path& dir, const SuiteRecord& s) {
  const nlohmann::json j = {
      {"format", kSuiteRecordFormat}, {"name", s.name}, {"source", s.source}, {"fingerprint", s.fingerprint}, {"cells", s.cells},
      {"runs", s.keys.size()},        {"keys", s.keys}};
  const fs::path file = dir / kSuiteRecordName;
  const fs::path tmp = dir / fmt::format("{}.{}.tmp", kSuiteRecordName, ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    if (!out.flush()) throw InputError(fmt::format("{}: cannot write", tmp.string()));
  }
  fs::rename(tmp, file);  // readers see the whole record or none
}

}  // namespace

std::string shard_file_name(int shard, int shards) {
  return shards == 1 ? "runs.jsonl" : fmt::format("runs-{}-of-{}.jsonl", shard, shards);
}

std::vector<fs::path> run_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string fn = e.path().filename().string();
    if (fn.rfind("runs", 0) == 0 && e.path().extension() == ".jsonl" && e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> complete_lines(const fs::path& file, bool* torn, std::vector<int>* numbers) {
  const std::string text = read_all(file);
  std::vector<std::string> lines;
  if (numbers) numbers->clear();
  size_t a = 0;
  int number = 0;
  for (size_t b; (b = text.find('\n', a)) != std::string::npos; a = b + 1) {
    ++number;
    if (b == a) continue;
    lines.emplace_back(text, a, b - a);
    if (numbers) numbers->push_back(number);
  }
  if (torn) *torn = a < text.size();
  return lines;
}

nlohmann::json trace_json(const std::vector<solvers::TracePoint>& trace) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : trace) j.push_back({p.t, p.objective});
  return j;
}

std::vector<solvers::TracePoint> trace_from_json(const nlohmann::json& line, const std::string& where) {
  std::vector<solvers::TracePoint> out;
  if (!line.is_object() || !line.contains("trace")) return out;
  const nlohmann::json& tr = line["trace"];
  auto refuse = [&](const std::string& why) { throw InputError(fmt::format("{}: trace: {}", where, why)); };
  if (!tr.is_array()) refuse("must be an array of [t, L] pairs");
  for (size_t i = 0; i < tr.size(); ++i) {
    const nlohmann::json& p = tr[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      refuse(fmt::format("point {} must be [t, L] with two numbers", i + 1));
    const solvers::TracePoint tp{p[0].get<double>(), p[1].get<double>()};
    if (!(std::isfinite(tp.t) && tp.t >= 0)) refuse(fmt::format("point {}: time must be a finite number >= 0", i + 1));
    // 0 is a real objective: every goal at a robot's start (coinciding cities).
    if (!(std::isfinite(tp.objective) && tp.objective >= 0))
      refuse(fmt::format("point {}: objective must be a finite number >= 0", i + 1));
    if (!out.empty() && tp.t < out.back().t) refuse(fmt::format("point {}: time goes back", i + 1));
    if (!out.empty() && !(tp.objective < out.back().objective))
      refuse(fmt::format("point {}: objective does not decrease", i + 1));
    out.push_back(tp);
  }
  return out;
}

std::optional<std::string> run_key(const std::string& line) {
  const auto j = nlohmann::json::parse(line, nullptr, false);
  if (!j.is_object() || !j.contains("key") || !j["key"].is_string()) return std::nullopt;
  return j["key"].get<std::string>();
}

std::set<std::string> recorded_keys(const fs::path& dir) {
  std::set<std::string> keys;
  for (const auto& f : run_files(dir))
    for (const auto& line : complete_lines(f))
      if (auto k = run_key(line)) keys.insert(std::move(*k));
  return keys;
}

std::optional<SuiteRecord> read_suite_record(const fs::path& dir) {
  const fs::path file = dir / kSuiteRecordName;
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(read_all(file));
    if (j.at("format") != kSuiteRecordFormat)
      throw InputError(fmt::format("{}: unknown format {}", file.string(), json_describe(j["format"])));
    SuiteRecord s;
    s.name = j.at("name").get<std::string>();
    s.source = j.at("source").get<std::string>();
    s.fingerprint = j.at("fingerprint").get<std::string>();
    s.cells = j.at("cells").get<std::map<std::string, std::string>>();
    s.keys = j.at("keys").get<std::vector<std::string>>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a suite record ({})", file.string(), e.what()));
  }
}

void refuse_other_writers(const fs::path& dir, int shard, int shards) {
  const fs::path own = dir / shard_file_name(shard, shards);
  for (const auto& f : run_files(dir)) {
    if (!being_written(f)) continue;
    if (f == own) throw_shard_busy(own, shard, shards);
    // A writer of another shard count may write runs of this shard: wait for nobody, refuse.
    if (shard_count_of(f.filename().string()) != shards)
      throw InputError(fmt::format(
          "{}: being written by another bench process, whose runs overlap those of --shard {}/{}; shards that run at the "
          "same time must all use the same N",
          f.string(), shard, shards));
  }
}

std::optional<SuiteRecord> refuse_other_suite(const fs::path& dir, const SuiteRecord& suite, const fs::path& except) {
  auto rec = read_suite_record(dir);
  if (!rec || rec->fingerprint == suite.fingerprint) return rec;
  const std::string record = (dir / kSuiteRecordName).string();
  // Shards slice the suite's run list: writers with different lists would overlap.
  for (const auto& f : run_files(dir))
    if (f != except && being_written(f))
      throw InputError(fmt::format(
          "{}: another bench process writes this folder ({}) with another suite ('{}' from {}); shards that run at the same "
          "time must run the same suite",
          record, f.filename().string(), rec->name, rec->source));
  for (const auto& [cell, fp] : suite.cells)
    if (const auto it = rec->cells.find(cell); it != rec->cells.end() && it->second != fp)
      throw InputError(fmt::format(
          "{}: the folder records runs of {} made with other settings (problem, solver parameters, base_seed or time_limit "
          "differ in '{}' from {}): use another --out",
          record, cell, rec->name, rec->source));
  return rec;
}

ShardWriter::ShardWriter(const fs::path& dir, int shard, int shards, const SuiteRecord& suite)
    : file_(dir / shard_file_name(shard, shards)) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(fmt::format("{}: cannot create the folder ({})", dir.string(), ec.message()));
  const FolderLock folder(dir);
  refuse_other_writers(dir, shard, shards);
  fd_ = open_or_throw(file_, O_RDWR | O_CREAT | O_APPEND);
  if (const int err = flock_retry(fd_, LOCK_EX | LOCK_NB)) {
    ::close(fd_);
    if (err == EWOULDBLOCK) throw_shard_busy(file_, shard, shards);
    throw_no_flock(file_, err);
  }
  try {
    const auto rec = refuse_other_suite(dir, suite, file_);
    if (!rec || rec->fingerprint != suite.fingerprint) write_suite_record(dir, suite);  // the suite now run
    // Only this process appends to file_, so a line without its newline is its own torn write.
    const std::string own = read_all(file_);
    const size_t keep = own.rfind('\n') == std::string::npos ? 0 : own.rfind('\n') + 1;
    if (keep < own.size() && ::ftruncate(fd_, static_cast<off_t>(keep)) != 0)
      throw InputError(fmt::format("{}: cannot cut the torn last line ({})", file_.string(), errno_text(errno)));
    recorded_ = recorded_keys(dir);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

ShardWriter::~ShardWriter() { ::close(fd_); }

void ShardWriter::append(const std::string& line) {
  // One write for the whole line; a short write is continued, an error leaves a torn line.
  for (size_t off = 0; off < line.size();) {
    const ssize_t w = ::write(fd_, line.data() + off, line.size() - off);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw InputError(fmt::format("{}: cannot write ({})", file_.string(), errno_text(errno)));
    }
    off += static_cast<size_t>(w);
  }
}

}  // namespace polymtsp::bench
