#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include <rapteam/proxy/adapter_registry.hpp>

namespace rapteam::proxy {

void AdapterRegistry::add(AdapterManifest manifest, AdapterMaker make) {
  if (manifest.name.empty()) {
    throw std::invalid_argument("an adapter must register under a name");
  }
  if (!make) {
    throw std::invalid_argument("adapter '" + manifest.name + "' registers no maker");
  }
  if (contains(manifest.name)) {
    throw std::invalid_argument("adapter '" + manifest.name + "' is registered twice");
  }
  auto at =
      std::lower_bound(entries_.begin(), entries_.end(), manifest.name,
                       [](const Entry& e, const std::string& n) { return e.manifest.name < n; });
  entries_.insert(at, Entry{std::move(manifest), std::move(make)});
}

void AdapterRegistry::replace_maker(std::string_view name, AdapterMaker make) {
  auto it = std::find_if(entries_.begin(), entries_.end(),
                         [&](const Entry& e) { return e.manifest.name == name; });
  if (it == entries_.end() || !make) {
    throw std::invalid_argument("no adapter '" + std::string(name) + "' to give a maker to");
  }
  it->make = std::move(make);
}

void AdapterRegistry::serve_unnamed_with(std::string_view name) {
  if (!contains(name)) {
    throw std::invalid_argument("adapter '" + std::string(name) + "' is not registered");
  }
  unnamed_ = std::string(name);
}

const AdapterRegistry::Entry* AdapterRegistry::entry(std::string_view name) const {
  auto it = std::find_if(entries_.begin(), entries_.end(),
                         [&](const Entry& e) { return e.manifest.name == name; });
  return it == entries_.end() ? nullptr : &*it;
}

const AdapterManifest* AdapterRegistry::find(std::string_view name) const {
  const Entry* e = entry(name);
  return e ? &e->manifest : nullptr;
}

std::vector<const AdapterManifest*> AdapterRegistry::manifests() const {
  std::vector<const AdapterManifest*> out;
  for (const auto& e : entries_) {
    out.push_back(&e.manifest);
  }
  return out;
}

std::vector<std::string> AdapterRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) {
    out.push_back(e.manifest.name);
  }
  return out;
}

Diagnostic AdapterRegistry::unknown(const top::RapSpec& spec) const {
  std::string message = fmt::format(
      "RAP '{}' names adapter '{}', which this program does not register", spec.id, spec.adapter);
  const auto known = names();
  if (auto near = did_you_mean(spec.adapter, known)) {
    message += fmt::format("; did you mean '{}'?", *near);
  } else if (known.empty()) {
    message += "; it registers none";
  } else {
    message += fmt::format("; it registers {}", fmt::join(known, ", "));
  }
  return {spec.where, std::move(message)};
}

std::vector<Diagnostic> AdapterRegistry::check(const top::Roster& roster) const {
  std::vector<Diagnostic> out;
  for (const top::RapSpec& spec : roster.raps()) {
    const std::string& name = spec.adapter.empty() ? unnamed_ : spec.adapter;
    if (name.empty()) {
      continue;  // no adapter named, none chosen by the program: the proxy decides alone
    }
    const Entry* e = entry(name);
    if (e == nullptr) {
      out.push_back(unknown(spec));
      continue;
    }
    for (auto& problem :
         check_parameters(e->manifest, spec.parameters, fmt::format("adapter '{}'", name))) {
      auto where = spec.parameter_where.find(problem.parameter);
      out.push_back({where == spec.parameter_where.end() ? spec.where : where->second,
                     fmt::format("RAP '{}': {}", spec.id, problem.message)});
    }
  }
  return out;
}

std::unique_ptr<RapAdapter> AdapterRegistry::make(
    const top::RapSpec& spec, const std::shared_ptr<const top::Roster>& roster) const {
  const std::string& name = spec.adapter.empty() ? unnamed_ : spec.adapter;
  if (name.empty()) {
    return nullptr;
  }
  const Entry* e = entry(name);
  if (e == nullptr) {
    throw LoadError({unknown(spec)});
  }
  return e->make(spec, roster);
}

AdapterFactory AdapterRegistry::factory(std::shared_ptr<const top::Roster> roster) const {
  return
      [this, roster = std::move(roster)](const top::RapSpec& spec) { return make(spec, roster); };
}

}  // namespace rapteam::proxy
