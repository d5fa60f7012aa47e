#pragma once
// polymtsp view PLAN.json [--map MAP] --out plan.html: the interactive viewer page of a plan
// (viz::plan_viewer_html).
#include "cli_common.hpp"

namespace polymtsp::cli {

/// Registers `view`.
void add_view_commands(CLI::App& app, Commands& cmds);

}  // namespace polymtsp::cli
