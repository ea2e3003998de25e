// The crowd RAP adapter: one RAP made of many people who vote. When its proxy gives it a
// coordination role that needs a spatial decision ("where does the tele-actor go next?", "which
// part of the city matters most?"), it opens a voting period of a set length on the proxy's
// executor, collects the people's votes, and answers with the majority consensus region (seeds
// 001 and 000): it posts the decision as beliefs that plans match, marks the role done, and keeps
// every voter's leadership score (in SQLite, when given a store). A thin layer over sdv::Crowd.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/lifetime.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/sdv/crowd.hpp>
#include <rapteam/sdv/store.hpp>
#include <rapteam/sdv_adapter/decision.hpp>

namespace rapteam::sdv_adapter {

/// Makes the beliefs a decision is posted as (replacing default_beliefs).
using BeliefMaker = std::function<std::vector<Belief>(const Decision& decision)>;

/// One kind of decision the crowd makes: the roles whose capability is `capability`.
struct DecisionSpec {
  std::string capability;  ///< "DecideDirection", "DeterminePriority"
  /// How long people vote (seed 001 IV: "30- to 60-s voting images"; seed 000 V: 30 s).
  Duration period = std::chrono::seconds(30);
  /// Further periods after one in which nobody voted, before the role is given up.
  int retries = 2;
  CandidateSource candidates;  ///< null: decisions name no candidate
  BeliefSpec beliefs;          ///< what default_beliefs posts
  BeliefMaker make_beliefs;    ///< null: default_beliefs(decision, beliefs)
};

/// Everything a crowd RAP needs.
struct CrowdRapOptions {
  /// The crowd's name in the store (its voters' scores are kept under it); must not be empty.
  std::string crowd;
  /// The voting image, the voters' interest functions, the cut and the leadership scores.
  sdv::CrowdOptions analysis;
  /// The decisions it makes; a role with any other capability is given up at once.
  std::vector<DecisionSpec> decisions;
  /// Null: nothing persists. Otherwise images, votels, results and scores are written to it and
  /// the scores are restored from it on construction. Shared so that several crowds (two
  /// Tele-Twister teams) may use one file.
  std::shared_ptr<sdv::SdvStore> store;
  /// Votes a voter may cast (first vote and moves) in one period; later ones are refused, which
  /// bounds what one client can make the adapter remember.
  int max_votes_per_voter = 1000;

  /// The spec for a capability, or null.
  [[nodiscard]] DecisionSpec* decision(std::string_view capability);
  [[nodiscard]] const DecisionSpec* decision(std::string_view capability) const;
};

/// An open voting period, as a front end shows it.
struct OpenPeriod {
  PeriodId id = 0;
  RoleInfo role;
  int attempt = 1;
  TimePoint opens_at{};
  TimePoint closes_at{};
  sdv::ImageGrid grid;  ///< the voting image (width, height) and its grid
};

/// What became of one vote.
enum class VoteStatus {
  counted,   ///< in the open period: it is the voter's votel now
  late,      ///< its period is over (closed, or past its end): not counted
  not_open,  ///< no such period is open (none yet, or an id the adapter never gave)
  invalid,   ///< malformed: off the image, not a finite number, an empty or overlong voter id,
             ///< an unusable covariance, or too many votes from one voter
};

struct VoteReceipt {
  VoteStatus status = VoteStatus::not_open;
  std::string message;  ///< why it was not counted, for the person who voted; empty if counted
  double t = 0.0;       ///< when counted: seconds since the period opened

  [[nodiscard]] bool counted() const { return status == VoteStatus::counted; }
};

/// "counted", "late", "not-open", "invalid".
[[nodiscard]] std::string_view to_string(VoteStatus status);

/// Longest voter id accepted, in bytes.
inline constexpr std::size_t kMaxVoterId = 256;

class CrowdRap;

/// What a front end (a web page, simulated voters, a test) hears from a crowd RAP. Called on the
/// proxy's executor; a listener may vote from inside period_opened.
class CrowdListener {
 public:
  virtual ~CrowdListener() = default;
  /// A period opened: show the image, the question (role.name, role.binding) and the deadline.
  virtual void period_opened(CrowdRap& /*rap*/, const OpenPeriod& /*period*/) {}
  /// A period closed and was analysed; if decision.decided(), the beliefs are posted.
  virtual void period_closed(CrowdRap& /*rap*/, const Decision& /*decision*/) {}
  /// A period ended without analysis: its role was revoked (the question no longer matters).
  virtual void period_abandoned(CrowdRap& /*rap*/, const OpenPeriod& /*period*/) {}
  /// The adapter is being destroyed: forget it.
  virtual void detached(CrowdRap& /*rap*/) {}
};

/// The adapter. Roles it can decide are queued and voted on one at a time, in the order the proxy
/// assigned them (one crowd looks at one image at a time). A role revoked while its period is open
/// abandons the period. A period with no votes posts the decision belief with decided = false and
/// outcome = "no-votes" and opens another period for the same role, up to DecisionSpec::retries
/// times; then the role is given up (RapContext::give_up). Everything runs on the proxy's executor;
/// vote() must be called there too (a web server hands votes over with executor().post). The
/// executor must not run tasks of a destroyed adapter: destroy it with its proxy's team, or after
/// the executor stops.
class CrowdRap final : public RapAdapter {
 public:
  /// Throws std::invalid_argument for unusable options (an empty crowd name, no decisions, two
  /// specs for one capability, a period that is not positive, negative retries, an unusable image)
  /// and sdv::StoreError when the store cannot be read.
  explicit CrowdRap(CrowdRapOptions options);
  ~CrowdRap() override;
  CrowdRap(const CrowdRap&) = delete;
  CrowdRap& operator=(const CrowdRap&) = delete;

  // RapAdapter ------------------------------------------------------------------------------
  void attach(RapContext& context) override;
  /// Accepts domain roles whose capability it decides, rejects anything else.
  void offer(OfferId offer, const RoleInfo& role) override;
  void assigned(const RoleInfo& role) override;
  void revoked(const RoleInfo& role, RevokeReason reason) override;

  // Front end -------------------------------------------------------------------------------
  /// `listener` hears every period from now on; it must outlive the adapter or unlisten first.
  void listen(CrowdListener& listener);
  void unlisten(CrowdListener& listener);

  /// `voter` puts (or moves) their votel to `at` in period `period`, now. Never throws for bad
  /// input: the receipt says what became of the vote and why.
  VoteReceipt vote(PeriodId period, std::string_view voter, sdv::Point at,
                   std::optional<sdv::Covariance> shape = std::nullopt);

  /// The open period, if any.
  [[nodiscard]] const OpenPeriod* open_period() const;
  /// The open period's votels and live consensus (VotingSession::consensus), if any.
  [[nodiscard]] const sdv::VotingSession* live() const { return crowd_.session(); }
  /// Roles waiting for a period, the open one excluded.
  [[nodiscard]] std::size_t queued() const { return queue_.size(); }
  /// Every voter's leadership scores (restored from the store on construction).
  [[nodiscard]] const sdv::LeadershipBoard& leadership() const { return crowd_.leadership(); }
  [[nodiscard]] const CrowdRapOptions& options() const { return options_; }
  /// The proxy's context; null before attach.
  [[nodiscard]] RapContext* context() const { return context_; }
  /// The proxy's executor. Throws std::logic_error before attach.
  [[nodiscard]] Executor& executor() const;

 private:
  struct Job {
    RoleInfo role;
    const DecisionSpec* spec = nullptr;
    int attempt = 1;
  };
  struct Active {
    Job job;
    OpenPeriod period;
    Executor::TimerId timer = 0;
    std::map<std::string, int, std::less<>> votes;  // per voter, this period
  };

  void start_next();
  void close_period();
  void post_decision(const Job& job, const Decision& decision);
  void give_up(const RoleInfo& role, std::string reason);
  std::vector<CrowdListener*> listeners() const { return listeners_; }

  CrowdRapOptions options_;
  sdv::Crowd crowd_;
  RapContext* context_ = nullptr;
  std::deque<Job> queue_;
  std::optional<Active> active_;
  PeriodId next_period_ = 1;
  std::vector<CrowdListener*> listeners_;
  // Per capability: the candidates the last decision found inside, to retract them.
  std::map<std::string, std::vector<Candidate>, std::less<>> last_inside_;
  // Timer tasks hold a weak reference: a destroyed adapter's timers do nothing.
  Lifetime<CrowdRap> lifetime_{*this};  // a period's closing timer runs only while it lasts
};

}  // namespace rapteam::sdv_adapter
