#include <functional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/core/lifetime.hpp>

namespace rapteam {
namespace {

struct Owner {
  int runs = 0;
  Lifetime<Owner> lifetime{*this};
  std::function<void()> later() {
    return lifetime.guard([](Owner& self) { ++self.runs; });
  }
};

TEST(Lifetime, AGuardedTaskRunsWhileItsOwnerLives) {
  Owner owner;
  auto task = owner.later();
  task();
  task();
  EXPECT_EQ(owner.runs, 2);
}

TEST(Lifetime, AGuardedTaskOfADestroyedOwnerDoesNothing) {
  auto owner = std::make_unique<Owner>();
  auto task = owner->later();
  owner.reset();
  task();  // would touch freed memory without the guard (ASan would say so)
  SUCCEED();
}

TEST(Lifetime, EndedLifetimeStopsTasksAlreadyGuarded) {
  Owner owner;
  auto task = owner.later();
  owner.lifetime.end();
  task();
  EXPECT_EQ(owner.runs, 0);
}

TEST(Lifetime, RenewStopsOldTasksButNotNewOnes) {
  Owner owner;
  auto old_task = owner.later();
  owner.lifetime.renew();
  auto new_task = owner.later();
  old_task();
  new_task();
  EXPECT_EQ(owner.runs, 1);
}

}  // namespace
}  // namespace rapteam
