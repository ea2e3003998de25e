// `rapteam adapters [--json]`: the adapters this build registers, each with the manifest of the
// roster parameters it reads (name, type, range, default, meaning): what a roster may name in
// Adapter="..." and <Parameter Name="...">, and what `rapteam validate` checks rosters against.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"

namespace rapteam::cli {

namespace {

nlohmann::json bound(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

void print_json(const proxy::AdapterRegistry& registry) {
  nlohmann::json out = nlohmann::json::array();
  for (const AdapterManifest* m : registry.manifests()) {
    nlohmann::json parameters = nlohmann::json::array();
    for (const ParameterSpec& p : m->parameters) {
      nlohmann::json j = {{"name", p.name},
                          {"type", std::string(to_string(p.type))},
                          {"expects", p.expectation()},
                          {"default", p.default_value},
                          {"doc", p.doc}};
      if (p.type == ParameterType::Number || p.type == ParameterType::Integer) {
        j["low"] = bound(p.low);
        j["low_open"] = p.low_open;
        j["high"] = bound(p.high);
        j["high_open"] = p.high_open;
      }
      if (!p.choices.empty()) {
        j["choices"] = p.choices;
      }
      parameters.push_back(std::move(j));
    }
    out.push_back({{"name", m->name}, {"doc", m->doc}, {"parameters", std::move(parameters)}});
  }
  std::printf("%s\n", out.dump(2).c_str());
}

void print_text(const proxy::AdapterRegistry& registry) {
  bool first = true;
  for (const AdapterManifest* m : registry.manifests()) {
    std::printf("%s%s: %s\n", first ? "" : "\n", m->name.c_str(), m->doc.c_str());
    first = false;
    if (m->parameters.empty()) {
      std::printf("  (no parameters)\n");
    }
    for (const ParameterSpec& p : m->parameters) {
      std::string line =
          fmt::format("  {:<20} {:<8} {}", p.name, to_string(p.type), p.expectation());
      if (!p.default_value.empty()) {
        line += fmt::format("; default {}", p.default_value);
      }
      if (!p.doc.empty()) {
        line += fmt::format(". {}", p.doc);
      }
      std::printf("%s\n", line.c_str());
    }
  }
}

}  // namespace

void add_adapters_command(CLI::App& app, std::shared_ptr<const proxy::AdapterRegistry> registry) {
  auto* cmd = app.add_subcommand(
      "adapters",
      "List the adapters this build registers, each with the roster parameters it reads (name, "
      "type, range, default)");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print them as JSON");
  cmd->callback([registry = std::move(registry), json] {
    if (*json) {
      print_json(*registry);
    } else {
      print_text(*registry);
    }
  });
}

}  // namespace rapteam::cli
