// A team clock that runs `scale` times as fast as the executor under it: now() is the inner
// clock's time x scale, and a task due at team time t runs at inner time t / scale. `rapteam run
// --processes` gives its proxies and its simulator this clock, so that a scenario step of 30 s of
// team time (TeamParameters::step_seconds) passes in --step-seconds of wall-clock time and every
// timer of the team (the chief's response delay, autonomy timeouts, recirculation) keeps its
// length in steps. Processes with the same --epoch and --time-scale tell the same team time.
#pragma once

#include <rapteam/interfaces/executor.hpp>

namespace rapteam::cli {

class ScaledExecutor final : public Executor {
 public:
  /// `scale` > 0; `inner` outlives this.
  ScaledExecutor(Executor& inner, double scale) : inner_(inner), scale_(scale) {}

  TimePoint now() const override;
  TimerId schedule_at(TimePoint at, Task task) override;
  bool cancel(TimerId id) override { return inner_.cancel(id); }

 private:
  Executor& inner_;
  double scale_;
};

}  // namespace rapteam::cli
