#pragma once
// The output files of one command: checked before any work starts, written only when all of
// them have been produced, so a failed run leaves nothing behind and a run never fails late on a
// path that was unusable from the start.
//
// How a target is written depends on what it is (checked up front, symlinks resolved):
//  - a regular file or a new name: through a temporary file in the same directory, then rename
//    over the target, so nobody sees a half-written file. A symlink keeps pointing where it did:
//    the file it points to is the one replaced.
//  - a FIFO or a device (/dev/null, /dev/stdout, /dev/full, ...): written directly; renaming
//    over it would replace it by a regular file.
//  - "-": standard output.
//  - a directory output (e.g. one PNG per epoch): its files go into a temporary directory next
//    to the target during the run and are moved into place by commit().
// Every failure is an InputError "OPTION PATH: reason" (e.g. "--out /dev/full: cannot write (No
// space left on device)"); the apps turn it into exit status 2.
#include <sys/types.h>

#include <string>
#include <vector>

namespace polymtsp::io {

class Outputs {
 public:
  Outputs() = default;
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;
  /// Removes every temporary file and directory unless commit() succeeded.
  ~Outputs();

  /// Registers and checks the output file given to `option` (used in messages). An empty path
  /// means "not asked for": the handle is valid but disabled. Refuses a directory, a missing or
  /// unwritable parent directory, a socket, a symlink loop, a second output to standard output
  /// and a second output to the same file.
  int add_file(const std::string& option, const std::string& path);
  /// Registers and checks an output directory (created at commit if missing; files already in
  /// it are kept unless replaced by a file of the same name). Empty path: disabled.
  int add_directory(const std::string& option, const std::string& path);
  /// Registers an input file of the command (`what` names it in messages: "the map", "--plan"),
  /// so that no output replaces it: an output that is the same file (symlinks and hard links
  /// included) is refused, whichever was registered first. Names that do not exist, standard
  /// input and devices are not inputs that could be lost and are ignored.
  void add_input(const std::string& what, const std::string& path);

  bool enabled(int id) const;
  /// True if some output goes to standard output (so reports must go to stderr).
  bool uses_stdout() const;

  /// Content of a file output (ignored when disabled). Held in memory until commit().
  void set(int id, std::string content);
  /// Writes the file `name` (a plain file name) of a directory output now, during the run, into
  /// its temporary directory (created on first use); commit() moves it into place. Ignored when
  /// disabled. Throws InputError when it cannot be written (e.g. a full disk).
  void write_to_directory(int id, const std::string& name, const std::string& content);

  /// Writes every enabled output: first the content of every regular target to its temporary
  /// file (a full disk shows up here, before any target is touched), then the direct targets and
  /// standard output, then the renames. Throws InputError naming the output; temporaries are
  /// removed on failure. An enabled file output without content is an error (a bug in the caller).
  void commit();

 private:
  enum class Kind { Disabled, Stdout, Replace, Direct, Directory };
  struct Entry {
    std::string option, given;  ///< as on the command line
    Kind kind = Kind::Disabled;
    std::string target;  ///< symlinks resolved
    std::string key;     ///< canonical identity, to refuse two outputs to one file
    std::string content;
    bool has_content = false;
    std::string temp;        ///< temporary file or directory, once created
    bool has_inode = false;  ///< an existing regular file: dev and ino identify it
    dev_t dev = 0;
    ino_t ino = 0;
  };
  struct Input {
    std::string what, given;
    dev_t dev;
    ino_t ino;
  };
  void check_not_input(const Entry& e) const;
  Entry& entry(int id);
  int add(Entry e);
  void remove_temporaries() noexcept;
  std::vector<Entry> entries_;
  std::vector<Input> inputs_;
  bool committed_ = false;
};

/// Writes one file with the rules above (a one-output Outputs): for writers outside the command
/// line flow, e.g. report pictures.
void write_output_file(const std::string& path, const std::string& content);

}  // namespace polymtsp::io
