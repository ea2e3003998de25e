#include "scaled_executor.hpp"

#include <cmath>
#include <limits>

namespace rapteam::cli {

namespace {
TimePoint scaled(TimePoint t, double factor) {
  const double us = static_cast<double>(t.time_since_epoch().count()) * factor;
  // "Never" (TimePoint::max()) and anything beyond the clock's range stay at its end.
  if (!(us < static_cast<double>(std::numeric_limits<Duration::rep>::max()) / 2)) {
    return TimePoint::max();
  }
  return TimePoint(Duration(static_cast<Duration::rep>(std::llround(us))));
}
}  // namespace

TimePoint ScaledExecutor::now() const {
  return scaled(inner_.now(), scale_);
}

Executor::TimerId ScaledExecutor::schedule_at(TimePoint at, Task task) {
  return inner_.schedule_at(at == TimePoint::max() ? at : scaled(at, 1.0 / scale_),
                            std::move(task));
}

}  // namespace rapteam::cli
