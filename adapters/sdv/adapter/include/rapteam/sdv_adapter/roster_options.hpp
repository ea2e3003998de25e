// A crowd RAP configured from its roster entry (docs/roster.md): <Rap Adapter="sdv.crowd"> with
// <Parameter>s for the voting image, the period, the cut and the beliefs it posts, so that a team
// can use a crowd without writing C++ beyond one line of its adapter factory.
#pragma once

#include <memory>
#include <string_view>

#include <rapteam/core/parameters.hpp>
#include <rapteam/proxy/adapter_registry.hpp>
#include <rapteam/sdv_adapter/crowd_rap.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::sdv_adapter {

/// The Adapter name a roster gives a crowd RAP.
inline constexpr std::string_view kCrowdAdapter = "sdv.crowd";

/// The parameters a crowd RAP reads, each with its type, range, default and meaning (docs/sdv.md;
/// `rapteam adapters` lists them): crowd, decides, period, retries, width, height, grid, sigma,
/// cut, ratio, connectivity, window, alpha, belief, choice-field, candidate-class, candidate-key,
/// candidates, store, max-votes-per-voter.
[[nodiscard]] const AdapterManifest& crowd_manifest();

/// Registers kCrowdAdapter (make_crowd_rap) into `registry`: what a composition root calls.
void register_adapters(proxy::AdapterRegistry& registry);

/// Options from a roster entry's parameters, read through crowd_manifest().
/// Without `decides`, the crowd decides every capability the roster gives it. Every decision gets
/// the same period, retries, beliefs and candidates; set DecisionSpec::candidates afterwards for
/// candidates only the program knows. `store` opens (or creates) that SQLite file. Throws
/// std::invalid_argument naming the roster position, the RAP and the parameter for an unknown
/// parameter (with a near miss suggested) or a bad value; sdv::StoreError if the store cannot be
/// opened.
[[nodiscard]] CrowdRapOptions crowd_rap_options(const top::RapSpec& spec);

/// A crowd RAP for a roster entry whose Adapter is kCrowdAdapter, else null: what an
/// AdapterFactory returns for it. Throws as crowd_rap_options and the CrowdRap constructor do.
[[nodiscard]] std::unique_ptr<CrowdRap> make_crowd_rap(const top::RapSpec& spec);

}  // namespace rapteam::sdv_adapter
