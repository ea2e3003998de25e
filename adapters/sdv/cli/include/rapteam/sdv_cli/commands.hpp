// The sdv component's subcommand of `rapteam` (adapters/sdv/cli/).
#pragma once

#include <rapteam/command/command.hpp>

namespace rapteam::cli {

/// `rapteam sdv`: analyses one spatial-dynamic-voting image (docs/sdv.md).
void add_sdv_command(CLI::App& app);
/// `rapteam vote`: people vote on a picture in their browsers (rapteam/sdv_cli/vote_server.hpp).
void add_vote_command(CLI::App& app);

}  // namespace rapteam::cli
