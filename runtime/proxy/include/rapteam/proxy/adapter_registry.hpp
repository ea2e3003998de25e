// The adapters a program knows, each under the name a roster's Adapter="..." gives, with the
// manifest of the roster parameters it reads. No global state: the composition root (the
// rapteam program, an example, the harness, the rescue team) builds a registry and hands it to
// each component's register_adapters(); teams are then built through it, and `rapteam validate`
// and `rapteam adapters` read the same manifests. See docs/roster.md.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/core/parameters.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::proxy {

/// Makes the adapter of one RAP from its roster entry (the whole roster at hand, for adapters
/// that refer to other RAPs, or keep per-roster state such as the camera a director commands);
/// may return null for a RAP whose proxy decides alone.
using AdapterMaker = std::function<std::unique_ptr<RapAdapter>(
    const top::RapSpec&, const std::shared_ptr<const top::Roster>&)>;

class AdapterRegistry {
 public:
  /// Registers `manifest.name`; throws std::invalid_argument if the name is empty or taken.
  void add(AdapterManifest manifest, AdapterMaker make);
  /// Replaces the maker of a registered name (a program that builds, say, its crowd RAP its own
  /// way keeps the component's manifest); throws std::invalid_argument for an unknown name.
  void replace_maker(std::string_view name, AdapterMaker make);
  /// The adapter that serves RAPs with no Adapter="..." (the roster leaves the choice to the
  /// program); none by default: such a RAP gets no adapter. Must be registered.
  void serve_unnamed_with(std::string_view name);

  [[nodiscard]] const AdapterManifest* find(std::string_view name) const;
  [[nodiscard]] bool contains(std::string_view name) const { return find(name) != nullptr; }
  /// Every manifest, by name.
  [[nodiscard]] std::vector<const AdapterManifest*> manifests() const;
  [[nodiscard]] std::vector<std::string> names() const;

  /// Every mistake in the roster's adapter names and parameters, each at its FILE:LINE:COL (the
  /// <Parameter>'s, or the <Rap>'s), with a did-you-mean where a registered name is near.
  [[nodiscard]] std::vector<Diagnostic> check(const top::Roster& roster) const;

  /// The adapter of `spec`; throws rapteam::LoadError (located, with did-you-mean) for an
  /// adapter name nobody registered, and the maker's std::invalid_argument for bad parameters.
  [[nodiscard]] std::unique_ptr<RapAdapter> make(
      const top::RapSpec& spec, const std::shared_ptr<const top::Roster>& roster) const;
  /// A factory for SimulatedTeam that makes every RAP of `roster` through this registry. The
  /// registry must outlive the factory.
  [[nodiscard]] AdapterFactory factory(std::shared_ptr<const top::Roster> roster) const;

 private:
  struct Entry {
    AdapterManifest manifest;
    AdapterMaker make;
  };
  [[nodiscard]] const Entry* entry(std::string_view name) const;
  [[nodiscard]] Diagnostic unknown(const top::RapSpec& spec) const;

  std::vector<Entry> entries_;  // by name
  std::string unnamed_;
};

}  // namespace rapteam::proxy
