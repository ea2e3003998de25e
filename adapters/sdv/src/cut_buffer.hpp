// The volume cut's working memory as ConsensusFinder keeps it: raw (never zero-filled) storage
// for the positive cell values and their ping-pong copy, reused between analyses.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include <rapteam/sdv/consensus.hpp>
#include <rapteam/sdv/threshold.hpp>

namespace rapteam::sdv::detail {

/// volume_cut with its scratch space in `buffer`; the same result as the public overloads.
[[nodiscard]] Threshold volume_cut(std::span<const double> values, double ratio,
                                   VolumeMeasure measure, double tolerance, CutBuffer& buffer);

}  // namespace rapteam::sdv::detail
