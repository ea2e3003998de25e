#include <rapteam/state/interval_set.hpp>

namespace rapteam::state {

bool IntervalSet::contains(std::size_t x) const {
  auto it = runs_.upper_bound(x);
  if (it == runs_.begin()) {
    return false;
  }
  --it;
  return x <= it->second;
}

std::size_t IntervalSet::next_absent(std::size_t x) const {
  auto it = runs_.upper_bound(x);
  if (it == runs_.begin()) {
    return x;
  }
  --it;
  return x <= it->second ? it->second + 1 : x;
}

void IntervalSet::insert(std::size_t x) {
  if (contains(x)) {
    return;
  }
  std::size_t first = x;
  std::size_t last = x;
  auto next = runs_.upper_bound(x);
  if (next != runs_.begin()) {
    auto previous = std::prev(next);
    if (previous->second + 1 == x) {
      first = previous->first;
      runs_.erase(previous);
    }
  }
  if (next != runs_.end() && next->first == x + 1) {
    last = next->second;
    runs_.erase(next);
  }
  runs_.emplace(first, last);
}

void IntervalSet::erase(std::size_t x) {
  auto it = runs_.upper_bound(x);
  if (it == runs_.begin()) {
    return;
  }
  --it;
  const std::size_t first = it->first;
  const std::size_t last = it->second;
  if (x > last) {
    return;
  }
  runs_.erase(it);
  if (first < x) {
    runs_.emplace(first, x - 1);
  }
  if (x < last) {
    runs_.emplace(x + 1, last);
  }
}

}  // namespace rapteam::state
