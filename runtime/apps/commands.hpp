// The subcommands that belong to the runtime itself (validate, test, bench). The components' own
// commands are declared in their cli headers (rapteam/sdv_cli/, rapteam/camera_cli/,
// rapteam/rescue_cli/); main.cpp gathers all of them.
#pragma once

#include <memory>
#include <vector>

#include <rapteam/command/command.hpp>
#include <rapteam/proxy/adapter_registry.hpp>

namespace rapteam::cli {

/// `rapteam validate`; `more` are the document types the components of this build load, and
/// `adapters` the adapters they register (rosters are checked against their manifests).
void add_validate_command(CLI::App& app, std::vector<command::DocumentType> more,
                          std::shared_ptr<const proxy::AdapterRegistry> adapters);
/// `rapteam adapters`: lists `registry` (adapters_command.cpp).
void add_adapters_command(CLI::App& app, std::shared_ptr<const proxy::AdapterRegistry> registry);
void add_test_command(CLI::App& app);   // test_command.cpp
void add_bench_command(CLI::App& app);  // bench_command.cpp

}  // namespace rapteam::cli
