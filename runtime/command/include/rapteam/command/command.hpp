// What a component's subcommand of `rapteam` may rely on. Each component (sdv, camera, rescue)
// adds its own commands to the application through a function of its own; the program in
// runtime/apps/ only gathers them. A command reports failure by printing its own message to
// stderr and throwing CLI::RuntimeError with one of the exit statuses below.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <rapteam/core/diagnostic.hpp>

namespace rapteam::command {

/// Exit statuses, one convention for every command.
inline constexpr int kExitOk = 0;      ///< success
inline constexpr int kExitFailed = 1;  ///< a check or a test failed, or the work could not be done
inline constexpr int kExitUsage = 2;   ///< bad usage: an unknown option, a value out of range

/// A kind of document that a component loads and the runtime does not (the rescue component's
/// <Scenario>). `rapteam validate` hands it every file whose root element is `root_element`:
/// `check` appends every error to its second argument and returns how many files were valid.
struct DocumentType {
  std::string root_element;
  std::string one;   ///< "scenario": how the summary line names one such file
  std::string many;  ///< "scenarios"
  std::function<std::size_t(const std::vector<std::filesystem::path>&, std::vector<Diagnostic>&)>
      check;
};

}  // namespace rapteam::command
