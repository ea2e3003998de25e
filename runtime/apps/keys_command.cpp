// `rapteam keys --out DIR (--roster FILE | --proxy NAME ...)`: the team's keys for mutual TLS
// over TCP (issue 12, item 3), made with OpenSSL's C API (rapteam/net/team_keys.hpp): the team
// CA (unless DIR has one already, which then signs) and a certificate and key per proxy, keys
// with permissions 0600. Prints each file written; never prints key material.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <rapteam/net/team_keys.hpp>
#include <rapteam/top/loader.hpp>

#include "commands.hpp"

namespace rapteam::cli {

namespace {

struct KeysOptions {
  std::string out;
  std::string roster;
  std::vector<std::string> proxies;
  net::TeamKeysOptions keys;
};

void run_keys(const KeysOptions& options) {
  std::vector<RapId> names = options.proxies;
  if (!options.roster.empty()) {
    command::require_readable_files({options.roster});
    auto loaded = top::load_roster(options.roster);
    if (!loaded) {
      for (const auto& e : loaded.errors)
        std::fprintf(stderr, "%s\n", e.str().c_str());
      std::fprintf(stderr, "rapteam keys: the roster has errors; no keys made\n");
      throw CLI::RuntimeError(command::kExitFailed);
    }
    for (const auto& rap : loaded.value->raps())
      names.push_back(rap.id);
  }
  if (names.empty()) {
    std::fprintf(stderr, "rapteam keys: no proxies: give --roster FILE or --proxy NAME\n");
    throw CLI::RuntimeError(command::kExitUsage);
  }
  try {
    const auto result = net::make_team_keys(options.out, names, options.keys);
    std::printf("%s\n", result.made_ca ? "made the team CA" : "signed with the team CA found");
    for (const auto& file : result.written)
      std::printf("wrote %s\n", file.string().c_str());
  } catch (const net::KeysError& error) {
    std::fprintf(stderr, "rapteam keys: error: %s\n", error.what());
    throw CLI::RuntimeError(command::kExitFailed);
  }
}

}  // namespace

void add_keys_command(CLI::App& app) {
  auto options = std::make_shared<KeysOptions>();
  auto* keys = app.add_subcommand(
      "keys",
      "Make the team's certificate authority and a TLS certificate and key per proxy (for "
      "proxies over TCP with mutual TLS)");
  keys->footer(
      "DIR receives ca.crt (copy it to every machine), ca.key (the CA's key: keep it here), and "
      "proxies/<name>.crt and proxies/<name>.key per proxy (copy them to that proxy's machine "
      "only). Keys are ECDSA P-256, files of keys 0600. A DIR that has a CA already signs with "
      "it, to add proxies to a team; existing proxy keys are kept unless --force.");
  keys->add_option("--out", options->out, "DIR: where the keys go")->required();
  keys->add_option("--roster", options->roster, "a roster: one certificate per RAP in it");
  keys->add_option("--proxy", options->proxies, "a proxy's name (repeatable)");
  keys->add_option("--team", options->keys.team_name, "the team's name, in the CA's subject")
      ->capture_default_str();
  keys->add_option("--days", options->keys.days, "validity of the certificates made")
      ->check(CLI::Range(1, 36500))
      ->capture_default_str();
  keys->add_flag("--force", options->keys.overwrite, "replace proxies' keys that exist");
  keys->callback([options] { run_keys(*options); });
}

}  // namespace rapteam::cli
