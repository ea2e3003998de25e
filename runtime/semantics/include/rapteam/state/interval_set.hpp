// A set of integers kept as disjoint runs, so that "the first integer at or after x that is not
// in the set" is one logarithmic lookup however long the run it starts in. select() uses it to
// jump over thousands of teammates known to be busy.
#pragma once

#include <cstddef>
#include <map>

namespace rapteam::state {

class IntervalSet {
 public:
  void insert(std::size_t x);
  void erase(std::size_t x);
  bool contains(std::size_t x) const;
  /// The smallest y >= x that is not in the set.
  std::size_t next_absent(std::size_t x) const;
  bool empty() const { return runs_.empty(); }
  std::size_t runs() const { return runs_.size(); }

 private:
  std::map<std::size_t, std::size_t> runs_;  // first -> last, inclusive, disjoint, not adjacent
};

}  // namespace rapteam::state
