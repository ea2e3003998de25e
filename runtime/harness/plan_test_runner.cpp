#include <algorithm>
#include <memory>
#include <set>

#include <fmt/format.h>

#include <rapteam/testing/plan_test_checker.hpp>
#include <rapteam/testing/plan_test_loader.hpp>
#include <rapteam/testing/plan_test_runner.hpp>
#include <rapteam/testing/team_harness.hpp>
#include <rapteam/top/loader.hpp>

namespace rapteam::testing {

namespace {

std::string names_text(const std::vector<std::string>& ids) {
  return ids.empty() ? std::string("none") : fmt::format("{}", fmt::join(ids, ", "));
}

bool is_true(const std::string& text) {
  return text == "true" || text == "1";
}

std::optional<RoleKind> role_kind(const std::string& text) {
  if (text == "domain")
    return RoleKind::Domain;
  if (text == "allocation")
    return RoleKind::Allocation;
  if (text == "meta-reasoning")
    return RoleKind::MetaReasoning;
  return std::nullopt;
}

/// A step that did not happen as written: the test stops there (later steps would only fail as
/// knock-on errors of this one).
struct StepFailed {
  std::string text;
};

/// One test on a fresh team, step by step.
class TestRun {
 public:
  TestRun(std::shared_ptr<const top::PlanLibrary> plans, std::shared_ptr<const top::Roster> roster,
          bool trace)
      : plans_(std::move(plans)), roster_(std::move(roster)), tracing_(trace) {}

  PlanTestOutcome run(const PlanTestCase& test) {
    outcome_.name = test.name.text;
    HarnessOptions options;
    options.team.trace = true;
    const PlanTestSetup& setup = test.setup;
    if (setup.max_asked) {
      options.team.params.max_asked = top::MaxAsked::parse(setup.max_asked->text);
    }
    if (setup.instantiation) {
      options.team.params.instantiation = setup.instantiation->text == "SensedOnly"
                                              ? coordination::Params::Instantiation::SensedOnly
                                              : coordination::Params::Instantiation::AnyProxy;
    }
    options.team.seed = setup.seed.value_or(options.team.seed);
    options.team.link.latency = setup.latency.value_or(options.team.link.latency);
    options.team.link.loss = setup.loss.value_or(options.team.link.loss);
    link_ = options.team.link;
    team_ = std::make_unique<TeamHarness>(plans_, roster_, options);
    if (tracing_) {
      start_trace();
    }
    for (std::size_t i = 0; i < test.steps.size(); ++i) {
      const PlanTestStep& step = test.steps[i];
      if (tracing_) {
        outcome_.trace.push_back(fmt::format("{:.6f}s --- {} <{}>", to_seconds(team_->now()),
                                             step.where.str(), step.element));
      }
      try {
        if (step.is_expectation()) {
          expect(step);
        } else {
          perform(step);
        }
      } catch (const StepFailed& failed) {
        fail(step, failed.text);
        if (i + 1 < test.steps.size()) {
          fail(step, fmt::format("the test stops here: {} later step(s) not run",
                                 test.steps.size() - i - 1));
        }
        break;
      } catch (const std::exception& e) {
        fail(step, e.what());
        break;
      }
    }
    return std::move(outcome_);
  }

 private:
  void fail(const PlanTestStep& where, const std::string& text) {
    outcome_.failures.push_back(fmt::format("{}: {}", where.where.str(), text));
  }

  void start_trace() {
    team_->team().transport().on_trace(
        [this](const comm::TraceEntry& entry) { outcome_.trace.push_back(entry.str()); });
    for (const auto& proxy : team_->team().proxies()) {
      if (auto* rap = dynamic_cast<ScriptedRap*>(proxy->adapter())) {
        rap->on_event([this, id = proxy->id()](const std::string& line) {
          outcome_.trace.push_back(
              fmt::format("{:.6f}s {}: {}", to_seconds(team_->now()), id, line));
        });
      }
    }
  }

  static RoleRef role_of(const PlanTestStep& s) { return {s.text("Plan"), s.text("Role")}; }

  void perform(const PlanTestStep& s) {
    TeamHarness& team = *team_;
    const std::string& n = s.element;
    if (n == "Rap") {
      const std::string answers = s.text("Answers");
      const auto answer = answers == "accept"   ? ScriptedRap::Answer::Accept
                          : answers == "reject" ? ScriptedRap::Answer::Reject
                                                : ScriptedRap::Answer::Silent;
      team.rap(s.text("Id")).answer_offers(answer, s.seconds.value_or(Duration{}));
    } else if (n == "Sense") {
      Belief belief(s.text("Class"), s.text("Id"));
      for (const Field& field : s.fields) {
        belief.set(field.name, field.value);
      }
      team.sense(s.text("Rap"), std::move(belief));
    } else if (n == "Advance") {
      team.advance(s.seconds.value_or(Duration{}));
    } else if (n == "Settle") {
      if (!team.drain()) {
        throw StepFailed{
            "the team never went idle (a role keeps circulating, or a RAP keeps the team "
            "busy): use <Advance> instead"};
      }
    } else if (n == "Fail") {
      team.rap(s.text("Rap")).fail(s.text("Reason", "failed"));
    } else if (n == "FailProxy") {
      team.proxy(s.text("Proxy")).stop();
    } else if (n == "PeerStatus") {
      // The failure detector of the teammates' transports (heartbeats, a broker's last will).
      const RapId peer = s.text("Proxy");
      const PeerStatus status = s.text("Status") == "back" ? PeerStatus::Back : PeerStatus::Failed;
      for (const auto& proxy : team.team().proxies()) {
        const bool told = s.text("To").empty() ? proxy->id() != peer : proxy->id() == s.text("To");
        if (told) {
          team.team().transport().report_peer_status(proxy->id(), peer, status);
        }
      }
    } else if (n == "GiveUp") {
      team.rap(s.text("Rap")).give_up(role_of(s), s.text("Reason", "gave up"));
    } else if (n == "Done") {
      team.rap(s.text("Rap")).done(role_of(s));
    } else if (n == "Progress") {
      team.rap(s.text("Rap")).progress(role_of(s), s.number.value_or(0.0));
    } else if (n == "Drop") {
      team.rap(s.text("Rap")).drop(role_of(s));
    } else if (n == "Assign") {
      team.rap(s.text("Rap")).assign(role_of(s), s.text("To"));
    } else if (n == "Decide") {
      const std::string end = s.text("End");
      std::optional<Termination> how;
      if (end == "achieved")
        how = Termination::Achieved;
      else if (end == "unachievable")
        how = Termination::Unachievable;
      else if (end == "irrelevant")
        how = Termination::Irrelevant;
      team.rap(s.text("Rap")).decide(s.text("Plan"), how);
    } else if (n == "ReportCapability") {
      team.rap(s.text("Rap")).report_capability(s.text("Capability"), s.number.value_or(0.0));
    } else if (n == "ReportState") {
      team.rap(s.text("Rap")).report_state(s.fields);
    } else if (n == "Link") {
      comm::LinkConfig link{s.seconds.value_or(link_.latency), s.number.value_or(0.0)};
      team.team().transport().set_link(s.text("From"), s.text("To"), link);
      if (is_true(s.text("Both"))) {
        team.team().transport().set_link(s.text("To"), s.text("From"), link);
      }
    } else if (n == "Partition") {
      std::set<RapId> side;
      for (const Written& w : s.list) {
        side.insert(w.text);
      }
      team.team().transport().partition(std::move(side));
    } else if (n == "Heal") {
      team.team().transport().heal();
    } else if (n == "Answer") {
      ScriptedRap& rap = team.rap(s.text("Rap"));
      const auto& offers = rap.offers();
      auto open = std::find_if(offers.begin(), offers.end(), [](const ScriptedRap::Offer& o) {
        return !o.answered && !o.withdrawn;
      });
      if (open == offers.end()) {
        throw StepFailed{
            fmt::format("{} has no offer waiting for an answer ({} offer(s), {} withdrawn)",
                        s.text("Rap"), offers.size(),
                        std::count_if(offers.begin(), offers.end(),
                                      [](const ScriptedRap::Offer& o) { return o.withdrawn; }))};
      }
      rap.answer(open->id, is_true(s.text("Accept")));
    }
  }

  void expect(const PlanTestStep& s) {
    TeamHarness& team = *team_;
    const std::string& n = s.element;
    if (n == "ExpectPlan") {
      const auto* plan = team.proxy(s.text("Proxy")).plan(s.text("Plan"));
      const std::string expected = s.text("State");
      const std::string found = plan == nullptr  ? "unknown"
                                : plan->active() ? "active"
                                                 : std::string(to_string(*plan->ended));
      const bool ok = expected == "ended" ? plan != nullptr && !plan->active() : found == expected;
      if (!ok) {
        fail(s, fmt::format("expected {} to know {} as {}, found {}", s.text("Proxy"),
                            s.text("Plan"), expected, found));
      }
    } else if (n == "ExpectPlans") {
      const auto active = team.active_plans(s.text("Template"));
      if (!s.count.admits(active.size())) {
        fail(s, fmt::format("expected {} active {} plans, found {}: {}", s.count.str(),
                            s.text("Template"), active.size(), names_text(active)));
      }
    } else if (n == "ExpectHolder") {
      const auto& proxy = team.proxy(s.text("Proxy"));
      const auto* plan = proxy.plan(s.text("Plan"));
      const std::string found = proxy.holder(role_of(s)).value_or("");
      if (found != s.text("Rap")) {
        fail(s, fmt::format("expected {} to believe {} is held by {}, found {}", s.text("Proxy"),
                            role_of(s).str(), s.text("Rap").empty() ? "nobody" : s.text("Rap"),
                            found.empty() ? (plan == nullptr ? "no such plan" : "nobody") : found));
      }
    } else if (n == "ExpectHolders") {
      const auto holders = holders_of(role_of(s));
      if (!s.count.admits(holders.size())) {
        fail(s, fmt::format("expected {} RAP(s) to hold {}, found {}: {}", s.count.str(),
                            role_of(s).str(), holders.size(), names_text(holders)));
      }
    } else if (n == "ExpectExactlyOne") {
      std::vector<std::string> held;
      for (const Written& label : s.list) {
        for (const auto& rap : holders_of({s.text("Plan"), label.text})) {
          held.push_back(label.text + " by " + rap);
        }
      }
      if (held.size() != 1) {
        fail(s, fmt::format("expected exactly one of {}'s roles {} to be held, found {}: {}",
                            s.text("Plan"), s.text("Roles"), held.size(), names_text(held)));
      }
    } else if (n == "ExpectMessages") {
      std::uint64_t count = 0;
      for (const auto& entry : team.team().transport().trace()) {
        if (to_string(entry.type) == s.text("Type") && from_to(s, entry)) {
          ++count;
        }
      }
      if (!s.count.admits(count)) {
        fail(s, fmt::format("expected {} {} message(s){}, found {}", s.count.str(), s.text("Type"),
                            between(s), count));
      }
    } else if (n == "ExpectOrder") {
      std::vector<std::string> seen;
      std::size_t next = 0;
      for (const auto& entry : team.team().transport().trace()) {
        if (entry.lost || !from_to(s, entry)) {
          continue;
        }
        seen.emplace_back(to_string(entry.type));
        if (next < s.list.size() && to_string(entry.type) == s.list[next].text) {
          ++next;
        }
      }
      if (next < s.list.size()) {
        std::vector<std::string> expected;
        for (const Written& w : s.list) {
          expected.push_back(w.text);
        }
        fail(s, fmt::format("expected the messages{} to include {} in that order; no {} after "
                            "the first {} of them; delivered: {}",
                            between(s), names_text(expected), s.list[next].text, next,
                            names_text(seen)));
      }
    } else if (n == "ExpectOffers") {
      const auto kind = role_kind(s.text("Kind"));
      std::uint64_t count = 0;
      for (const auto& offer : team.rap(s.text("Rap")).offers()) {
        if ((s.attribute("Plan") == nullptr || offer.role.role.plan == s.text("Plan")) &&
            (s.attribute("Role") == nullptr || offer.role.role.label == s.text("Role")) &&
            (!kind || offer.role.kind == *kind) &&
            (s.attribute("Withdrawn") == nullptr ||
             offer.withdrawn == is_true(s.text("Withdrawn")))) {
          ++count;
        }
      }
      if (!s.count.admits(count)) {
        fail(s, fmt::format("expected {} to have been offered {}{} {} time(s), found {}",
                            s.text("Rap"), filters(s), kind ? " (" + s.text("Kind") + ")" : "",
                            s.count.str(), count));
      }
    } else if (n == "ExpectTold") {
      const bool told = team.rap(s.text("Rap")).holds(role_of(s));
      const bool expected = is_true(s.text("Told"));
      if (told != expected) {
        fail(s, fmt::format("expected {} {} told it has {}{}", s.text("Rap"),
                            expected ? "to be" : "not to be", role_of(s).str(),
                            expected ? " (and not to have let it go or lost it since)" : ""));
      }
    } else if (n == "ExpectAllocationRoles") {
      // The expert's proxy is asked, not its RAP: an autonomous expert's proxy performs the
      // tasks it takes without telling its RAP.
      std::uint64_t count = 0;
      for (const auto& task : team.proxy(s.text("Rap")).tasks()) {
        count += task.stage == proxy::TaskStage::Performing ? 1 : 0;
      }
      if (!s.count.admits(count)) {
        fail(s, fmt::format("expected {} to hold {} role-allocation role(s), found {}",
                            s.text("Rap"), s.count.str(), count));
      }
    }
  }

  /// The RAPs whose own proxies believe they hold `role` (more than one: a double allocation).
  std::vector<std::string> holders_of(const RoleRef& role) {
    std::vector<std::string> out;
    for (const auto& proxy : team_->team().proxies()) {
      if (proxy->roles_held().contains(role)) {
        out.push_back(proxy->id());
      }
    }
    return out;
  }

  static bool from_to(const PlanTestStep& s, const comm::TraceEntry& entry) {
    return (s.attribute("From") == nullptr || entry.from == s.text("From")) &&
           (s.attribute("To") == nullptr || entry.to == s.text("To"));
  }
  static std::string between(const PlanTestStep& s) {
    return (s.attribute("From") != nullptr ? " from " + s.text("From") : std::string()) +
           (s.attribute("To") != nullptr ? " to " + s.text("To") : std::string());
  }
  static std::string filters(const PlanTestStep& s) {
    std::string text = s.attribute("Plan") != nullptr ? s.text("Plan") : std::string("any role");
    if (s.attribute("Role") != nullptr) {
      text += (s.attribute("Plan") != nullptr ? "/" : " labelled ") + s.text("Role");
    }
    if (s.attribute("Withdrawn") != nullptr) {
      text += is_true(s.text("Withdrawn")) ? ", withdrawn," : ", not withdrawn,";
    }
    return text;
  }

  std::shared_ptr<const top::PlanLibrary> plans_;
  std::shared_ptr<const top::Roster> roster_;
  bool tracing_;
  comm::LinkConfig link_;
  std::unique_ptr<TeamHarness> team_;
  PlanTestOutcome outcome_;
};

/// A plan-test file with the roster and plans it names, loaded and checked together.
struct LoadedTests {
  std::vector<rapteam::Diagnostic> errors;
  std::optional<PlanTestSuite> suite;
  std::shared_ptr<const top::PlanLibrary> plans;
  std::shared_ptr<const top::Roster> roster;
};

LoadedTests load_tests(const std::filesystem::path& file) {
  LoadedTests out;
  auto suite = load_plan_tests(file);
  if (!suite.ok()) {
    out.errors = std::move(suite.errors);
    return out;
  }
  out.suite = std::move(*suite.value);
  const auto base = file.parent_path();
  // A file the test names but that is not there is reported where it is named.
  auto missing = [&](const Written& named) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(base / named.text, ec)) {
      return false;
    }
    out.errors.push_back({named.where, fmt::format("File: cannot read '{}' (looked for {})",
                                                   named.text, (base / named.text).string())});
    return true;
  };
  bool absent = missing(out.suite->roster);
  for (const Written& plans : out.suite->plans) {
    absent = missing(plans) || absent;
  }
  if (absent) {
    return out;
  }
  auto roster = top::load_roster(base / out.suite->roster.text);
  if (!roster.ok()) {
    out.errors.insert(out.errors.end(), roster.errors.begin(), roster.errors.end());
  } else {
    out.roster = std::make_shared<const top::Roster>(std::move(*roster.value));
  }
  std::vector<std::filesystem::path> plan_files;
  for (const Written& plans : out.suite->plans) {
    plan_files.push_back(base / plans.text);
  }
  auto plans = top::load_plans(plan_files);
  if (!plans.ok()) {
    out.errors.insert(out.errors.end(), plans.errors.begin(), plans.errors.end());
  } else {
    out.plans = std::make_shared<const top::PlanLibrary>(std::move(*plans.value));
  }
  if (out.errors.empty()) {
    out.errors = top::check_plans_against_roster(*out.plans, *out.roster);
    auto more = check_plan_tests(*out.suite, *out.plans, *out.roster);
    out.errors.insert(out.errors.end(), more.begin(), more.end());
    sort_diagnostics(out.errors);
  }
  return out;
}

}  // namespace

std::size_t PlanTestFileReport::passed() const {
  return static_cast<std::size_t>(std::count_if(
      tests.begin(), tests.end(), [](const PlanTestOutcome& t) { return t.passed(); }));
}

std::size_t PlanTestFileReport::failed() const {
  return tests.size() - passed();
}

PlanTestFileCheck check_plan_test_file(const std::filesystem::path& file) {
  LoadedTests loaded = load_tests(file);
  PlanTestFileCheck check;
  check.errors = std::move(loaded.errors);
  if (loaded.suite) {
    check.tests = loaded.suite->tests.size();
  }
  return check;
}

PlanTestFileReport run_plan_test_file(const std::filesystem::path& file,
                                      const PlanTestRunOptions& options) {
  PlanTestFileReport report;
  report.file = file.string();
  LoadedTests loaded = load_tests(file);
  if (!loaded.errors.empty()) {
    report.errors = std::move(loaded.errors);
    return report;
  }
  for (const PlanTestCase& test : loaded.suite->tests) {
    if (!options.filter.empty() && test.name.text.find(options.filter) == std::string::npos) {
      ++report.filtered_out;
      continue;
    }
    TestRun run(loaded.plans, loaded.roster, options.trace);
    report.tests.push_back(run.run(test));
  }
  return report;
}

}  // namespace rapteam::testing
