#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include <rapteam/sdv_adapter/crowd_rap.hpp>

namespace rapteam::sdv_adapter {

namespace {

const CrowdRapOptions& checked(const CrowdRapOptions& options) {
  if (options.crowd.empty()) {
    throw std::invalid_argument("a crowd RAP needs a crowd name");
  }
  if (options.decisions.empty()) {
    throw std::invalid_argument("crowd '" + options.crowd +
                                "' decides nothing: give it at least one decision capability");
  }
  std::set<std::string, std::less<>> seen;
  for (const DecisionSpec& spec : options.decisions) {
    if (spec.capability.empty()) {
      throw std::invalid_argument("crowd '" + options.crowd + "': a decision needs a capability");
    }
    if (!seen.insert(spec.capability).second) {
      throw std::invalid_argument("crowd '" + options.crowd + "': capability '" + spec.capability +
                                  "' is listed twice");
    }
    if (spec.period <= Duration::zero()) {
      throw std::invalid_argument("crowd '" + options.crowd + "': the voting period of '" +
                                  spec.capability + "' must be positive");
    }
    if (spec.retries < 0) {
      throw std::invalid_argument("crowd '" + options.crowd + "': retries of '" + spec.capability +
                                  "' must not be negative");
    }
    if (spec.beliefs.decision_class.empty() && !spec.make_beliefs) {
      throw std::invalid_argument("crowd '" + options.crowd + "': the decision of '" +
                                  spec.capability + "' needs a belief class");
    }
  }
  if (options.max_votes_per_voter < 1) {
    throw std::invalid_argument("crowd '" + options.crowd +
                                "': max_votes_per_voter must be at least 1");
  }
  return options;
}

}  // namespace

std::string_view to_string(VoteStatus status) {
  switch (status) {
    case VoteStatus::counted:
      return "counted";
    case VoteStatus::late:
      return "late";
    case VoteStatus::not_open:
      return "not-open";
    case VoteStatus::invalid:
      return "invalid";
  }
  return "?";
}

DecisionSpec* CrowdRapOptions::decision(std::string_view capability) {
  for (DecisionSpec& spec : decisions) {
    if (spec.capability == capability) {
      return &spec;
    }
  }
  return nullptr;
}

const DecisionSpec* CrowdRapOptions::decision(std::string_view capability) const {
  return const_cast<CrowdRapOptions*>(this)->decision(capability);
}

CrowdRap::CrowdRap(CrowdRapOptions options)
    : options_(std::move(options)),
      crowd_(checked(options_).crowd, options_.analysis, options_.store.get()) {}

CrowdRap::~CrowdRap() {
  // No executor call here: it may be gone already. The closing timer dies with the lifetime.
  lifetime_.end();
  for (CrowdListener* listener : listeners()) {
    listener->detached(*this);
  }
}

void CrowdRap::attach(RapContext& context) {
  context_ = &context;
}

Executor& CrowdRap::executor() const {
  if (context_ == nullptr) {
    throw std::logic_error("crowd '" + options_.crowd + "' is not attached to a proxy yet");
  }
  return context_->executor();
}

void CrowdRap::offer(OfferId offer, const RoleInfo& role) {
  if (context_ == nullptr) {
    return;
  }
  context_->answer(offer, role.kind == RoleKind::Domain && options_.decision(role.capability));
}

void CrowdRap::assigned(const RoleInfo& role) {
  if (context_ == nullptr || role.kind != RoleKind::Domain) {
    return;  // allocation and meta-reasoning roles are not the crowd's to answer: it holds them
  }
  if ((active_ && active_->job.role.role == role.role) ||
      std::any_of(queue_.begin(), queue_.end(),
                  [&](const Job& job) { return job.role.role == role.role; })) {
    return;  // told twice about one role: it is being decided already
  }
  const DecisionSpec* spec = options_.decision(role.capability);
  if (spec == nullptr) {
    std::string known;
    for (const DecisionSpec& s : options_.decisions) {
      known += (known.empty() ? "" : ", ") + s.capability;
    }
    give_up(role,
            "crowd '" + options_.crowd + "' decides " + known + ", not '" + role.capability + "'");
    return;
  }
  queue_.push_back(Job{role, spec, 1});
  start_next();
}

void CrowdRap::revoked(const RoleInfo& role, RevokeReason /*reason*/) {
  std::erase_if(queue_, [&](const Job& job) { return job.role.role == role.role; });
  if (!active_ || active_->job.role.role != role.role) {
    return;
  }
  const OpenPeriod period = active_->period;
  if (context_ != nullptr) {
    context_->executor().cancel(active_->timer);
  }
  active_.reset();
  try {
    crowd_.abandon();
  } catch (const std::exception&) {
    // The period is gone from memory; the store marks it abandoned on the next start.
  }
  for (CrowdListener* listener : listeners()) {
    listener->period_abandoned(*this, period);
  }
  start_next();
}

void CrowdRap::listen(CrowdListener& listener) {
  if (std::find(listeners_.begin(), listeners_.end(), &listener) == listeners_.end()) {
    listeners_.push_back(&listener);
  }
}

void CrowdRap::unlisten(CrowdListener& listener) {
  std::erase(listeners_, &listener);
}

const OpenPeriod* CrowdRap::open_period() const {
  return active_ ? &active_->period : nullptr;
}

VoteReceipt CrowdRap::vote(PeriodId period, std::string_view voter, sdv::Point at,
                           std::optional<sdv::Covariance> shape) {
  const auto refuse = [](VoteStatus status, std::string message) {
    return VoteReceipt{status, std::move(message), 0.0};
  };
  if (!active_ || active_->period.id != period) {
    if (period >= 1 && period < next_period_ && (!active_ || period < active_->period.id)) {
      return refuse(VoteStatus::late, "voting period " + std::to_string(period) + " is over");
    }
    return refuse(VoteStatus::not_open, "voting period " + std::to_string(period) + " is not open");
  }
  // The deadline is decided here, on the executor's integral clock, so that a vote at exactly
  // the closing time is late whether or not the closing task has run yet.
  const TimePoint now = context_->now();
  if (now >= active_->period.closes_at) {
    return refuse(VoteStatus::late, "voting period " + std::to_string(period) + " is over");
  }
  if (voter.empty()) {
    return refuse(VoteStatus::invalid, "a vote needs a voter id");
  }
  if (voter.size() > kMaxVoterId) {
    return refuse(VoteStatus::invalid,
                  "a voter id is at most " + std::to_string(kMaxVoterId) + " bytes long");
  }
  const sdv::ImageGrid& grid = active_->period.grid;
  if (!std::isfinite(at.x) || !std::isfinite(at.y) || !grid.contains(at)) {
    return refuse(VoteStatus::invalid, "the vote (" + std::to_string(at.x) + ", " +
                                           std::to_string(at.y) + ") is not on the " +
                                           std::to_string(grid.width) + " x " +
                                           std::to_string(grid.height) + " voting image");
  }
  auto count = active_->votes.find(voter);
  if (count != active_->votes.end() && count->second >= options_.max_votes_per_voter) {
    return refuse(VoteStatus::invalid, "voter '" + std::string(voter) + "' has voted " +
                                           std::to_string(count->second) +
                                           " times in this period, the most allowed");
  }
  const auto noted = [&](double t) {
    if (count == active_->votes.end()) {
      active_->votes.emplace(std::string(voter), 1);
    } else {
      ++count->second;
    }
    return VoteReceipt{VoteStatus::counted, {}, t};
  };
  try {
    return noted(crowd_.cast(voter, at, to_seconds(now), shape).t);
  } catch (const sdv::VotingClosed& e) {
    return refuse(VoteStatus::late, e.what());
  } catch (const std::invalid_argument& e) {
    return refuse(VoteStatus::invalid, e.what());
  } catch (const sdv::StoreError&) {
    // The votel is in the session, so it counts; only its batch did not reach the file, and the
    // next batch (at the latest, the close) writes it again.
    return noted(to_seconds(now - active_->period.opens_at));
  }
}

void CrowdRap::start_next() {
  while (!active_ && !queue_.empty() && context_ != nullptr) {
    Job job = std::move(queue_.front());
    queue_.pop_front();
    const TimePoint opens = context_->now();
    const TimePoint closes = opens + job.spec->period;
    try {
      crowd_.open(to_seconds(opens), to_seconds(job.spec->period));
    } catch (const std::exception& e) {
      give_up(job.role, std::string("crowd '") + options_.crowd +
                            "' could not open a voting period: " + e.what());
      continue;
    }
    Active active{std::move(job), {}, 0, {}};
    active.period = OpenPeriod{next_period_++, active.job.role, active.job.attempt,
                               opens,          closes,          options_.analysis.session.grid};
    active.timer = context_->executor().schedule_at(
        closes, lifetime_.guard([](CrowdRap& self) { self.close_period(); }));
    active_ = std::move(active);
    const OpenPeriod period = active_->period;  // listeners may vote, which touches active_
    for (CrowdListener* listener : listeners()) {
      listener->period_opened(*this, period);
    }
  }
}

void CrowdRap::close_period() {
  if (!active_) {
    return;
  }
  Active active = std::move(*active_);
  active_.reset();
  const Job& job = active.job;
  std::optional<Decision> decision;
  bool failed = false;
  try {
    sdv::ImageOutcome outcome = crowd_.close(to_seconds(active.period.closes_at));
    std::vector<Candidate> candidates;
    if (job.spec->candidates) {
      candidates = job.spec->candidates(job.role);
    }
    decision =
        make_decision(active.period.id, job.role, job.attempt, to_seconds(active.period.opens_at),
                      std::move(outcome), active.period.grid, std::move(candidates));
    post_decision(job, *decision);
  } catch (const std::exception& e) {
    // A store that fails, or a candidate source or belief maker that throws: the role cannot be
    // answered, so it goes back to allocation with the reason.
    failed = true;
    give_up(job.role, std::string("crowd '") + options_.crowd + "' could not decide: " + e.what());
  }
  if (!failed && !decision->decided()) {
    if (job.attempt <= job.spec->retries) {
      // Ask again at once, before any other queued role: the team is waiting for this one.
      queue_.push_front(Job{job.role, job.spec, job.attempt + 1});
    } else {
      give_up(job.role, "nobody voted in " + std::to_string(job.attempt) + " voting period" +
                            (job.attempt == 1 ? "" : "s"));
    }
  }
  if (decision) {
    for (CrowdListener* listener : listeners()) {
      listener->period_closed(*this, *decision);
    }
  }
  start_next();
}

void CrowdRap::post_decision(const Job& job, const Decision& decision) {
  const DecisionSpec& spec = *job.spec;
  std::vector<Belief> beliefs;
  if (spec.make_beliefs) {
    beliefs = spec.make_beliefs(decision);
  } else {
    beliefs = default_beliefs(decision, spec.beliefs);
    if (!spec.beliefs.candidate_class.empty() && decision.decided()) {
      // Candidates the previous decision raised and this one does not are lowered again, so
      // that the beliefs always say what the latest consensus is.
      std::vector<Candidate>& last = last_inside_[spec.capability];
      for (const Candidate& old : last) {
        const bool still = std::any_of(decision.inside.begin(), decision.inside.end(),
                                       [&](const Candidate& c) { return c.name == old.name; });
        if (!still) {
          beliefs.push_back(candidate_belief(old, spec.beliefs, decision, false, 0));
        }
      }
      last = decision.inside;
    }
  }
  for (Belief& belief : beliefs) {
    context_->observe(std::move(belief));
  }
  if (decision.decided()) {
    // After the beliefs, so that whatever the role's end starts can already match them.
    context_->done(job.role.role);
  }
}

void CrowdRap::give_up(const RoleInfo& role, std::string reason) {
  if (context_ != nullptr) {
    context_->give_up(role.role, std::move(reason));
  }
}

}  // namespace rapteam::sdv_adapter
