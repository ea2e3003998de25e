// State (seed 003, section 3.2): the blackboard of a proxy's beliefs about the world. Beliefs are
// keyed by (class, identity) and versioned, so "has this changed?" is one comparison; posting an
// equal belief changes nothing and triggers nothing. Beliefs that carry plan input fields are
// indexed by those fields, so the beliefs *about* a plan instance are found without a scan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/core/time.hpp>
#include <rapteam/interfaces/message.hpp>

namespace rapteam::state {

/// Where a belief came from: its own RAP (sensed), a teammate's proxy, or the proxy itself.
enum class Origin { Rap, Peer, Self };

struct BeliefRecord {
  Belief belief;
  std::uint64_t version = 0;  ///< the blackboard's sequence number at the last change
  TimePoint updated{};
  Origin origin = Origin::Self;
  RapId source;  ///< the teammate it came from, for Origin::Peer
};

class Blackboard {
 public:
  /// `indexed_fields`: the field names plans bind (their Input keys); beliefs are indexed by them.
  explicit Blackboard(std::set<std::string, std::less<>> indexed_fields = {});

  struct PostResult {
    bool changed = false;  ///< false when an equal belief was already there
    const BeliefRecord* record = nullptr;
  };

  /// Adds or replaces the belief with this (class, identity).
  PostResult post(Belief belief, Origin origin, TimePoint at, RapId source = {});
  /// Removes a belief; false when there was none.
  bool retract(std::string_view cls, std::string_view id);

  const BeliefRecord* find(std::string_view cls, std::string_view id) const;

  /// Calls f(const BeliefRecord&) for every belief that has every field of `binding` with its
  /// value (the beliefs "about" a plan instance). `binding` must use indexed fields only.
  template <typename F>
  void for_each_about(const Binding& binding, F&& f) const;

  /// Calls f(const BeliefRecord&) for every belief, in no particular order.
  template <typename F>
  void for_each(F&& f) const;

  std::size_t size() const { return count_; }
  std::uint64_t version() const { return version_; }
  const std::set<std::string, std::less<>>& indexed_fields() const { return indexed_fields_; }

 private:
  using Key = std::string;  // class + '\x1f' + identity
  static Key key_of(std::string_view cls, std::string_view id);
  static std::string index_key(std::string_view field, const Value& value);
  void index(const BeliefRecord& record);
  void unindex(const BeliefRecord& record);

  std::set<std::string, std::less<>> indexed_fields_;
  std::unordered_map<Key, BeliefRecord> records_;
  // index_key(field, value) -> the records carrying it. Node-based map: pointers stay valid.
  std::unordered_map<std::string, std::vector<const BeliefRecord*>> by_field_;
  std::size_t count_ = 0;
  std::uint64_t version_ = 0;
};

template <typename F>
void Blackboard::for_each_about(const Binding& binding, F&& f) const {
  if (binding.empty()) {
    for_each(f);
    return;
  }
  auto it = by_field_.find(index_key(binding.front().name, binding.front().value));
  if (it == by_field_.end()) {
    return;
  }
  for (const BeliefRecord* record : it->second) {
    bool about = true;
    for (std::size_t i = 1; i < binding.size() && about; ++i) {
      const Value* v = record->belief.get(binding[i].name);
      about = v != nullptr && *v == binding[i].value;
    }
    if (about) {
      f(*record);
    }
  }
}

template <typename F>
void Blackboard::for_each(F&& f) const {
  for (const auto& [key, record] : records_) {
    f(record);
  }
}

}  // namespace rapteam::state
