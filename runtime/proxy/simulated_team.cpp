#include <stdexcept>

#include <rapteam/proxy/simulated_team.hpp>

namespace rapteam::proxy {

SimulatedTeam::SimulatedTeam(std::shared_ptr<const top::PlanLibrary> plans,
                             std::shared_ptr<const top::Roster> roster, AdapterFactory adapters,
                             SimulatedTeamOptions options)
    : context_(std::make_shared<const state::TeamContext>(std::move(plans), std::move(roster))),
      transport_(executor_, options.seed, options.link),
      options_(std::move(options)),
      log_(options_.log != nullptr ? options_.log : &null_log_) {
  transport_.record_trace(options_.trace);
  const auto& raps = context_->roster().raps();
  journals_.resize(raps.size());
  crashed_.resize(raps.size());
  proxies_.reserve(raps.size());
  for (std::size_t i = 0; i < raps.size(); ++i) {
    by_id_.emplace(raps[i].id, proxies_.size());
    proxies_.push_back(make_proxy(i, adapters ? adapters(raps[i]) : nullptr));
  }
}

std::unique_ptr<Proxy> SimulatedTeam::make_proxy(std::size_t index,
                                                 std::unique_ptr<RapAdapter> adapter) {
  const top::RapSpec& spec = context_->roster().raps()[index];
  journals_[index] = options_.journals ? options_.journals(spec) : nullptr;
  ProxyConfig config{spec.id, context_, options_.params, options_.capabilities};
  return std::make_unique<Proxy>(
      std::move(config),
      ProxyServices{executor_, transport_, *log_, journals_[index].get(),
                    options_.observers ? options_.observers(spec) : nullptr},
      std::move(adapter));
}

void SimulatedTeam::crash(std::string_view id) {
  auto it = by_id_.find(id);
  if (it == by_id_.end()) {
    throw std::out_of_range("no proxy for RAP '" + std::string(id) + "'");
  }
  const std::size_t index = it->second;
  if (!proxies_[index]) {
    return;
  }
  crashed_[index] = proxies_[index]->release_adapter();
  proxies_[index].reset();
  journals_[index].reset();
}

void SimulatedTeam::restart(std::string_view id) {
  auto it = by_id_.find(id);
  if (it == by_id_.end()) {
    throw std::out_of_range("no proxy for RAP '" + std::string(id) + "'");
  }
  const std::size_t index = it->second;
  if (proxies_[index]) {
    throw std::logic_error("the proxy of '" + std::string(id) + "' has not crashed");
  }
  proxies_[index] = make_proxy(index, std::move(crashed_[index]));
  proxies_[index]->start();
}

void SimulatedTeam::start() {
  for (auto& proxy : proxies_) {
    if (proxy) {
      proxy->start();
    }
  }
}

Proxy& SimulatedTeam::proxy(std::string_view id) {
  auto it = by_id_.find(id);
  if (it == by_id_.end()) {
    throw std::out_of_range("no proxy for RAP '" + std::string(id) + "'");
  }
  if (!proxies_[it->second]) {
    throw std::logic_error("the proxy of '" + std::string(id) + "' crashed and was not restarted");
  }
  return *proxies_[it->second];
}

const Proxy& SimulatedTeam::proxy(std::string_view id) const {
  return const_cast<SimulatedTeam*>(this)->proxy(id);
}

void SimulatedTeam::sense(std::string_view id, Belief belief) {
  proxy(id).inject(std::move(belief), state::Origin::Rap);
}

bool SimulatedTeam::run_until_idle(std::size_t limit) {
  executor_.run_until_idle(limit);
  return executor_.idle();
}

}  // namespace rapteam::proxy
