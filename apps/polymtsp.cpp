// polymtsp command line: the only place that prints and exits. Each command group registers its
// subcommands (cmd_*.cpp); this file parses, dispatches and turns errors into exit statuses.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <string>
#include <string_view>

#include "cli_common.hpp"
#include "cmd_bench.hpp"
#include "cmd_export.hpp"
#include "cmd_grid.hpp"
#include "cmd_map.hpp"
#include "cmd_sense.hpp"
#include "cmd_solve.hpp"
#include "cmd_view.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/version.hpp"

using namespace polymtsp;

namespace {

// "polymtsp solve --help" for the subcommand that was being parsed, else "polymtsp --help".
std::string help_hint(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->parsed()) return fmt::format("polymtsp {} --help", sub->get_name());
  return "polymtsp --help";
}

// An option of some command named `name` ("--out", "-k") that takes a value.
bool takes_value(const CLI::App& app, std::string_view name) {
  for (const CLI::App* sub : app.get_subcommands({}))
    for (const CLI::Option* opt : sub->get_options())
      if (opt->get_expected_min() > 0 && opt->check_name(std::string(name))) return true;
  return false;
}

// An empty value ("--out $UNSET", "--fleet=") is refused before parsing: most options would take
// it for "not given" and go on without the file the user meant.
void refuse_empty_arguments(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const size_t eq = arg.find('=');
    if (arg.starts_with("--") && eq != std::string_view::npos && eq > 2 && eq + 1 == arg.size())
      throw InputError(fmt::format("{}: empty value", arg.substr(0, eq)));
    if (!arg.empty()) continue;
    if (i > 1 && takes_value(app, argv[i - 1])) throw InputError(fmt::format("{}: empty value", argv[i - 1]));
    throw InputError(fmt::format("command-line argument {} is empty", i));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"polymtsp: min-max multi-robot multigoal path planning in polygonal maps"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("polymtsp ") + kVersion);
  cli::Commands cmds;
  cli::add_map_commands(app, cmds);
  cli::add_solve_commands(app, cmds);
  cli::add_sense_commands(app, cmds);
  cli::add_export_commands(app, cmds);
  cli::add_grid_commands(app, cmds);
  cli::add_bench_commands(app, cmds);
  cli::add_view_commands(app, cmds);

  int status = 0;
  try {
    refuse_empty_arguments(app, argc, argv);
    app.parse(argc, argv);  // numeric options throw InputError from here
    for (const auto& c : cmds)
      if (c.sub->parsed()) status = c.run();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line and status 2, like every other bad input (CLI11's own codes are 100-120).
    fmt::print(stderr, "polymtsp: error: {} (see {})\n", e.what(), help_hint(app));
    return 2;
  } catch (const InputError& e) {
    fmt::print(stderr, "polymtsp: error: {}\n", e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    fmt::print(stderr, "polymtsp: error: {}\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "polymtsp: error: out of memory\n");
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "polymtsp: internal error: {}\n", e.what());
    return 4;
  }
  // Reports on stdout are buffered: a full disk or closed pipe shows up only here.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    fmt::print(stderr, "polymtsp: error: cannot write to standard output ({})\n", std::strerror(errno));
    return 2;
  }
  return status;
}
