#include <algorithm>

#include <rapteam/state/blackboard.hpp>

namespace rapteam::state {

Blackboard::Blackboard(std::set<std::string, std::less<>> indexed_fields)
    : indexed_fields_(std::move(indexed_fields)) {}

Blackboard::Key Blackboard::key_of(std::string_view cls, std::string_view id) {
  Key key;
  key.reserve(cls.size() + id.size() + 1);
  key.append(cls).push_back('\x1f');
  key.append(id);
  return key;
}

std::string Blackboard::index_key(std::string_view field, const Value& value) {
  // The value's type is part of the key: a string "3" and an integer 3 are different bindings.
  std::string key(field);
  key.push_back('\x1f');
  key.push_back(static_cast<char>('0' + value.index()));
  key.append(to_text(value));
  return key;
}

void Blackboard::index(const BeliefRecord& record) {
  for (const Field& field : record.belief.fields()) {
    if (indexed_fields_.contains(field.name)) {
      by_field_[index_key(field.name, field.value)].push_back(&record);
    }
  }
}

void Blackboard::unindex(const BeliefRecord& record) {
  for (const Field& field : record.belief.fields()) {
    if (!indexed_fields_.contains(field.name)) {
      continue;
    }
    auto it = by_field_.find(index_key(field.name, field.value));
    if (it == by_field_.end()) {
      continue;
    }
    auto& records = it->second;
    records.erase(std::remove(records.begin(), records.end(), &record), records.end());
    if (records.empty()) {
      by_field_.erase(it);
    }
  }
}

Blackboard::PostResult Blackboard::post(Belief belief, Origin origin, TimePoint at, RapId source) {
  auto [it, inserted] = records_.try_emplace(key_of(belief.cls(), belief.id()));
  BeliefRecord& record = it->second;
  if (!inserted) {
    if (record.belief == belief) {
      return {false, &record};
    }
    unindex(record);
  } else {
    ++count_;
  }
  record.belief = std::move(belief);
  record.version = ++version_;
  record.updated = at;
  record.origin = origin;
  record.source = std::move(source);
  index(record);
  return {true, &record};
}

bool Blackboard::retract(std::string_view cls, std::string_view id) {
  auto it = records_.find(key_of(cls, id));
  if (it == records_.end()) {
    return false;
  }
  unindex(it->second);
  records_.erase(it);
  --count_;
  ++version_;
  return true;
}

const BeliefRecord* Blackboard::find(std::string_view cls, std::string_view id) const {
  auto it = records_.find(key_of(cls, id));
  return it == records_.end() ? nullptr : &it->second;
}

}  // namespace rapteam::state
