#include "polymtsp/io/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp::io {

namespace fs = std::filesystem;

namespace {

// Linux's own limit on symlinks followed in one lookup (MAXSYMLINKS).
constexpr int kMaxSymlinkHops = 40;

std::string label_of(const std::string& option, const std::string& given) {
  return option.empty() ? given : fmt::format("{} {}", option, given);
}

[[noreturn]] void fail(const std::string& label, const std::string& reason) {
  throw InputError(fmt::format("{}: {}", label, reason));
}

[[noreturn]] void fail_errno(const std::string& label, const std::string& what, int err) {
  fail(label, fmt::format("{} ({})", what, std::strerror(err)));
}

struct Resolved {
  fs::path path;  ///< the given path with every symlink (of the last component) followed
  bool exists = false;
  bool in_place = false;  ///< a /proc magic link (e.g. behind /dev/stdout): never replaced
  struct stat st {};
};

// Follows symlinks of the last component by hand: the parent directory of a dangling symlink's
// target is where a new file must go, which fs::canonical cannot tell.
Resolved resolve(const std::string& label, const std::string& given) {
  Resolved r;
  r.path = given;
  for (int hop = 0;; ++hop) {
    if (lstat(r.path.c_str(), &r.st) != 0) {
      if (errno == ENOENT) return r;  // a new file (or a missing directory: checked by the caller)
      fail_errno(label, "cannot use this path", errno);
    }
    if (!S_ISLNK(r.st.st_mode)) {
      r.exists = true;
      return r;
    }
    if (r.path.string().rfind("/proc/", 0) == 0) {
      // /dev/stdout -> /proc/self/fd/1 -> "pipe:[123]" or the file the shell opened: such links
      // only work through open(2), so the target is written in place.
      if (stat(r.path.c_str(), &r.st) != 0) fail_errno(label, "cannot use this path", errno);
      r.exists = r.in_place = true;
      return r;
    }
    if (hop == kMaxSymlinkHops) fail(label, "too many levels of symbolic links");
    std::error_code ec;
    const fs::path link = fs::read_symlink(r.path, ec);
    if (ec) fail(label, fmt::format("cannot read the symbolic link ({})", ec.message()));
    r.path = link.is_absolute() ? link : r.path.parent_path() / link;
  }
}

fs::path parent_of(const fs::path& p) { return p.parent_path().empty() ? fs::path(".") : p.parent_path(); }

// The directory a new entry will be created in must exist, be a directory and be writable.
void check_parent(const std::string& label, const fs::path& dir) {
  struct stat st {};
  if (stat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) fail(label, fmt::format("directory {} does not exist", dir.string()));
    fail_errno(label, fmt::format("cannot use directory {}", dir.string()), errno);
  }
  if (!S_ISDIR(st.st_mode)) fail(label, fmt::format("{} is not a directory", dir.string()));
  if (access(dir.c_str(), W_OK | X_OK) != 0) fail_errno(label, fmt::format("directory {} is not writable", dir.string()), errno);
}

// Identity of a target for refusing two outputs to one file: its canonical directory and name.
std::string identity(const fs::path& target) {
  std::error_code ec;
  const fs::path dir = fs::canonical(parent_of(target), ec);
  return ((ec ? fs::absolute(parent_of(target)) : dir) / target.filename()).lexically_normal().string();
}

void write_all(int fd, const std::string& data, const std::string& label) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail_errno(label, "cannot write", err);
    }
    done += static_cast<size_t>(n);
  }
}

void close_checked(int fd, const std::string& label) {
  // close() reports deferred write errors (e.g. a full disk on NFS).
  if (::close(fd) != 0 && errno != EINTR) fail_errno(label, "cannot write", errno);
}

// Creates a new, unused name next to `target` ("DIR/.NAME.tmp-PID-N"): O_EXCL, so another
// process's file is never reused; mode 0666 less the umask, like any new file.
std::pair<std::string, int> create_temp_file(const fs::path& target, const std::string& label) {
  for (int n = 0; n < 1000; ++n) {
    const fs::path tmp = parent_of(target) / fmt::format(".{}.tmp-{}-{}", target.filename().string(), getpid(), n);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return {tmp.string(), fd};
    if (errno != EEXIST) fail_errno(label, "cannot create a temporary file next to it", errno);
  }
  fail(label, "cannot find an unused temporary file name next to it");
}

std::string create_temp_directory(const fs::path& where, const std::string& stem, const std::string& label) {
  for (int n = 0; n < 1000; ++n) {
    const fs::path tmp = where / fmt::format(".{}.tmp-{}-{}", stem, getpid(), n);
    if (::mkdir(tmp.c_str(), 0777) == 0) return tmp.string();
    if (errno != EEXIST) fail_errno(label, "cannot create a temporary directory", errno);
  }
  fail(label, "cannot find an unused temporary directory name");
}

}  // namespace

Outputs::~Outputs() {
  if (!committed_) remove_temporaries();
}

Outputs::Entry& Outputs::entry(int id) {
  if (id < 0 || id >= static_cast<int>(entries_.size())) throw std::logic_error("Outputs: unknown output handle");
  return entries_[id];
}

int Outputs::add(Entry e) {
  const std::string label = label_of(e.option, e.given);
  for (const Entry& other : entries_) {
    // Devices and FIFOs may take several outputs (--out /dev/null --svg /dev/null).
    if (e.kind == Kind::Disabled || e.kind == Kind::Direct || other.kind == Kind::Disabled || other.kind == Kind::Direct)
      continue;
    if (e.kind == Kind::Stdout && other.kind == Kind::Stdout)
      fail(label, fmt::format("only one output can go to standard output ('-'), and {} already does", other.option));
    if (e.key == other.key) fail(label, fmt::format("same file as {} {}", other.option, other.given));
  }
  entries_.push_back(std::move(e));
  return static_cast<int>(entries_.size()) - 1;
}

int Outputs::add_file(const std::string& option, const std::string& path) {
  Entry e;
  e.option = option;
  e.given = path;
  if (path.empty()) return add(std::move(e));
  const std::string label = label_of(option, path);
  if (path == "-") {
    e.kind = Kind::Stdout;
    e.key = path;  // "-"
    return add(std::move(e));
  }
  const Resolved r = resolve(label, path);
  if (r.exists && S_ISDIR(r.st.st_mode)) fail(label, "is a directory");
  if (r.path.filename().empty() || r.path.filename() == "." || r.path.filename() == "..")
    fail(label, "not a file name (ends with '/')");
  e.target = r.path.string();
  if (r.exists && S_ISSOCK(r.st.st_mode)) fail(label, "is a socket, not a file");
  if (r.exists && (r.in_place || !S_ISREG(r.st.st_mode))) {
    // FIFO or device: written in place, so it must be writable itself.
    if (access(r.path.c_str(), W_OK) != 0) fail_errno(label, "not writable", errno);
    e.kind = Kind::Direct;
    return add(std::move(e));
  }
  check_parent(label, parent_of(r.path));
  e.kind = Kind::Replace;
  e.key = identity(r.path);
  if (r.exists) {
    e.has_inode = true;
    e.dev = r.st.st_dev;
    e.ino = r.st.st_ino;
    check_not_input(e);
  }
  return add(std::move(e));
}

void Outputs::check_not_input(const Entry& e) const {
  for (const Input& in : inputs_)
    if (e.has_inode && in.dev == e.dev && in.ino == e.ino)
      fail(label_of(e.option, e.given),
           fmt::format("is {} ({}) of this command: writing it would replace it", in.what, in.given));
}

void Outputs::add_input(const std::string& what, const std::string& path) {
  if (path.empty() || path == "-") return;
  struct stat st {};
  if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;  // a reader reports what is wrong
  inputs_.push_back({what, path, st.st_dev, st.st_ino});
  for (const Entry& e : entries_) check_not_input(e);
}

int Outputs::add_directory(const std::string& option, const std::string& path) {
  Entry e;
  e.option = option;
  e.given = path;
  if (path.empty()) return add(std::move(e));
  const std::string label = label_of(option, path);
  if (path == "-") fail(label, "a directory output cannot go to standard output");
  Resolved r = resolve(label, path);
  if (r.path.filename().empty() && r.path.has_parent_path()) r.path = r.path.parent_path();  // "frames/"
  if (r.exists) {
    if (!S_ISDIR(r.st.st_mode)) fail(label, "exists and is not a directory");
    check_parent(label, r.path);  // the temporary directory goes inside it
  } else {
    check_parent(label, parent_of(r.path));
  }
  e.kind = Kind::Directory;
  e.target = r.path.string();
  e.key = identity(r.path);
  return add(std::move(e));
}

bool Outputs::enabled(int id) const {
  return id >= 0 && id < static_cast<int>(entries_.size()) && entries_[id].kind != Kind::Disabled;
}

bool Outputs::uses_stdout() const {
  for (const Entry& e : entries_)
    if (e.kind == Kind::Stdout) return true;
  return false;
}

void Outputs::set(int id, std::string content) {
  Entry& e = entry(id);
  if (e.kind == Kind::Disabled) return;
  if (e.kind == Kind::Directory) throw std::logic_error("Outputs::set on a directory output");
  e.content = std::move(content);
  e.has_content = true;
}

void Outputs::write_to_directory(int id, const std::string& name, const std::string& content) {
  Entry& e = entry(id);
  if (e.kind == Kind::Disabled) return;
  if (e.kind != Kind::Directory) throw std::logic_error("Outputs::write_to_directory on a file output");
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw std::logic_error(fmt::format("Outputs::write_to_directory: not a plain file name: {}", name));
  const std::string label = label_of(e.option, e.given);
  if (e.temp.empty()) {
    const fs::path target = e.target;
    std::error_code ec;
    if (fs::is_directory(target, ec))
      e.temp = create_temp_directory(target, "polymtsp", label);
    else
      e.temp = create_temp_directory(parent_of(target), target.filename().string(), label);
  }
  const fs::path file = fs::path(e.temp) / name;
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail_errno(label, fmt::format("cannot create {}", name), errno);
  write_all(fd, content, label);
  close_checked(fd, label);
}

void Outputs::commit() {
  try {
    for (Entry& e : entries_)
      if (e.kind != Kind::Disabled && e.kind != Kind::Directory && !e.has_content)
        throw std::logic_error(fmt::format("Outputs::commit: no content for {}", label_of(e.option, e.given)));
    // 1. Regular targets into temporary files: a full disk or quota fails here, nothing replaced.
    for (Entry& e : entries_) {
      if (e.kind != Kind::Replace) continue;
      const std::string label = label_of(e.option, e.given);
      auto [tmp, fd] = create_temp_file(e.target, label);
      e.temp = tmp;
      write_all(fd, e.content, label);
      if (::fsync(fd) != 0 && errno != EINVAL) {  // EINVAL: the file system cannot sync (harmless)
        const int err = errno;
        ::close(fd);
        fail_errno(label, "cannot write", err);
      }
      close_checked(fd, label);
    }
    // 2. Targets written in place (cannot be undone, so after everything that can fail early).
    for (Entry& e : entries_) {
      const std::string label = label_of(e.option, e.given);
      if (e.kind == Kind::Direct) {
        const int fd = ::open(e.target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd < 0) fail_errno(label, "cannot open", errno);
        write_all(fd, e.content, label);
        close_checked(fd, label);
      } else if (e.kind == Kind::Stdout) {
        std::fflush(stdout);
        if (std::fwrite(e.content.data(), 1, e.content.size(), stdout) != e.content.size() || std::fflush(stdout) != 0)
          fail_errno("standard output", "cannot write", errno);
      }
    }
    // 3. Renames into place.
    for (Entry& e : entries_) {
      const std::string label = label_of(e.option, e.given);
      if (e.kind == Kind::Replace) {
        if (std::rename(e.temp.c_str(), e.target.c_str()) != 0) fail_errno(label, "cannot replace the file", errno);
        e.temp.clear();
      } else if (e.kind == Kind::Directory) {
        const fs::path target = e.target;
        std::error_code ec;
        if (e.temp.empty()) {  // nothing was written: the (empty) directory is still the output
          if (!fs::is_directory(target, ec) && ::mkdir(target.c_str(), 0777) != 0) fail_errno(label, "cannot create", errno);
          continue;
        }
        if (!fs::exists(target, ec) && std::rename(e.temp.c_str(), target.c_str()) == 0) {
          e.temp.clear();
          continue;
        }
        for (const auto& f : fs::directory_iterator(e.temp)) {
          const fs::path to = target / f.path().filename();
          if (std::rename(f.path().c_str(), to.c_str()) != 0)
            fail_errno(label, fmt::format("cannot move {} into place", to.string()), errno);
        }
        fs::remove(e.temp, ec);
        e.temp.clear();
      }
    }
    committed_ = true;
  } catch (...) {
    remove_temporaries();
    throw;
  }
}

void Outputs::remove_temporaries() noexcept {
  for (Entry& e : entries_) {
    if (e.temp.empty()) continue;
    std::error_code ec;
    if (e.kind == Kind::Directory)
      fs::remove_all(e.temp, ec);
    else
      fs::remove(e.temp, ec);
    e.temp.clear();
  }
}

void write_output_file(const std::string& path, const std::string& content) {
  Outputs out;
  const int id = out.add_file("", path);
  out.set(id, content);
  out.commit();
}

}  // namespace polymtsp::io
