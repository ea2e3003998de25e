// The weak-self guard for work an object schedules on an executor that may outlive it (or run the
// work after the object is gone): a timer or posted task wrapped by guard() runs only while the
// object's Lifetime lasts. One helper instead of a shared_ptr<T*> or shared_ptr<bool> and a
// weak_ptr lambda in every adapter.
#pragma once

#include <memory>
#include <utility>

namespace rapteam {

template <typename T>
class Lifetime {
 public:
  /// Begins the lifetime of `owner` (usually `*this` of the object holding this member).
  explicit Lifetime(T& owner) : owner_(&owner), token_(std::make_shared<T*>(&owner)) {}
  Lifetime(const Lifetime&) = delete;
  Lifetime& operator=(const Lifetime&) = delete;

  /// `task` wrapped so that, when called, it calls task(owner) if this lifetime still lasts (and
  /// has not been renewed since), and does nothing otherwise.
  template <typename F>
  auto guard(F task) const {
    return [weak = std::weak_ptr<T*>(token_), task = std::move(task)]() mutable {
      if (const auto owner = weak.lock()) {
        task(**owner);
      }
    };
  }

  /// Ends the lifetime: no task guarded so far will run. Call it first thing in a destructor
  /// when the destructor does work that could run the executor.
  void end() { token_.reset(); }
  /// Ends the lifetime and begins a new one: tasks guarded so far never run, later ones do.
  void renew() { token_ = std::make_shared<T*>(owner_); }

 private:
  T* owner_;
  std::shared_ptr<T*> token_;
};

}  // namespace rapteam
