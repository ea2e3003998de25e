// The camera component's subcommand of `rapteam` (adapters/camera/cli/).
#pragma once

#include <rapteam/command/command.hpp>

namespace rapteam::cli {

/// `rapteam frame`: chooses one camera frame for many requests (docs/frame-selection.md).
void add_frame_command(CLI::App& app);

}  // namespace rapteam::cli
