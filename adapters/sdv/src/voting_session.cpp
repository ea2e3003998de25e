#include <cmath>

#include <rapteam/sdv/voting_session.hpp>

namespace rapteam::sdv {

VotingSession::VotingSession(const SessionOptions& options, double opens_at, double duration)
    : options_(options),
      opens_at_(opens_at),
      duration_(duration),
      ensemble_(options.grid, options.covariance, options.kernel) {
  validate(options_.consensus);
  if (!std::isfinite(opens_at) || !std::isfinite(duration) || !(duration > 0.0)) {
    throw std::invalid_argument(
        "a voting period needs a finite opening time and a positive "
        "duration");
  }
}

bool VotingSession::accepting(double now) const {
  return !closed_ && now >= opens_at_ && now < closes_at();
}

const Votel& VotingSession::cast(std::string_view voter, Point at, double now,
                                 std::optional<Covariance> covariance) {
  if (!std::isfinite(now)) {
    throw std::invalid_argument("the time of a vote must be finite");
  }
  if (!accepting(now)) {
    throw VotingClosed(closed_           ? "the voting period is closed"
                       : now < opens_at_ ? "the voting period has not opened yet"
                                         : "the voting period is over");
  }
  if (voter.empty()) {
    throw std::invalid_argument("a vote needs a voter id");
  }
  const KernelId kernel = covariance ? ensemble_.kernel(*covariance) : Ensemble::default_kernel;
  const Placement placement{at, kernel};
  auto [it, fresh] = by_id_.try_emplace(std::string(voter));
  try {
    if (fresh) {
      ensemble_.add(placement);
    } else {
      ensemble_.move(it->second.placement, placement);
    }
  } catch (...) {
    if (fresh) {
      by_id_.erase(it);
    }
    throw;
  }
  if (fresh) {
    order_.push_back(it->first);
  }
  it->second.placement = placement;
  it->second.votels.push_back(votels_.size());
  votels_.push_back({it->first, at, now - opens_at_, covariance});
  return votels_.back();
}

Consensus VotingSession::consensus() const {
  return find_consensus(ensemble_, options_.consensus);
}

void VotingSession::consensus(Consensus& out) const {
  // The session's own finder keeps the cut's and the labelling's working memory between calls,
  // and `out` keeps its label grid and region list: a refresh allocates nothing once warm.
  finder_.find(ensemble_, options_.consensus, out);
}

ImageOutcome VotingSession::close(double now) {
  if (closed_) {
    throw VotingClosed("the voting period is already closed");
  }
  if (!std::isfinite(now) || now < opens_at_) {
    throw std::invalid_argument("a voting period cannot close before it opens");
  }
  closed_ = true;
  ImageOutcome out;
  out.duration = std::min(now, closes_at()) - opens_at_;
  out.consensus = consensus();
  const ImageGrid& grid = options_.grid;
  out.voters.reserve(order_.size());
  for (const std::string& id : order_) {
    const Voter& voter = by_id_.at(id);
    const Votel& last = votels_[voter.votels.back()];
    VoterOutcome o;
    o.voter = id;
    o.at = last.at;
    o.arrived = last.t;
    o.votels = static_cast<int>(voter.votels.size());
    const int cell = grid.cell_of(last.at);
    o.region = out.consensus.region_of_cell(cell);
    o.in_majority = out.consensus.in_majority(cell);
    // Walk back over the voter's votels while they stay in the majority region: the stay began
    // with the earliest of them (docs/sdv.md, "Which time enters (T - t) / T").
    o.entered_majority = o.arrived;
    if (o.in_majority) {
      for (auto i = voter.votels.rbegin(); i != voter.votels.rend(); ++i) {
        const Votel& v = votels_[*i];
        if (!out.consensus.in_majority(grid.cell_of(v.at))) {
          break;
        }
        o.entered_majority = v.t;
      }
    }
    out.voters.push_back(std::move(o));
  }
  out.votels = votels_;
  return out;
}

}  // namespace rapteam::sdv
