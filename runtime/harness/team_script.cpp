#include <algorithm>
#include <charconv>
#include <map>
#include <memory>
#include <set>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/testing/plan_test_model.hpp>
#include <rapteam/testing/team_harness.hpp>
#include <rapteam/testing/team_script.hpp>
#include <rapteam/top/loader.hpp>
#include <rapteam/xml/attributes.hpp>
#include <rapteam/xml/parser.hpp>

namespace rapteam::testing {

namespace embedded {
std::string_view team_script_xsd();  // generated from plans/schema/team-script.xsd
}  // namespace embedded

namespace {

namespace fs = std::filesystem;
using xml::Element;

const xml::Schema& team_script_schema() {
  static const xml::Schema schema("team-script.xsd", embedded::team_script_xsd());
  return schema;
}

std::string attr(const Element& e, std::string_view name) {
  const auto* a = e.attribute(name);
  return a != nullptr ? a->value : std::string();
}

/// Every number of the script through the bounded attribute reader: located errors at load.
void check_numbers(const Element& e, std::vector<Diagnostic>& errors) {
  xml::AttributeReader reader(e, errors);
  (void)reader.integer("Seed", {.min = 0});
  for (const std::string_view name : {"Latency", "Delay", "Seconds"}) {
    (void)reader.seconds(name);
  }
  (void)reader.real("Loss", {.min = 0, .max = 1});
  if (const auto* a = e.attribute("MaxAsked"); a != nullptr) {
    const auto parsed = top::MaxAsked::parse(a->value);
    if (!parsed) {
      errors.push_back(
          {a->value_where, fmt::format("MaxAsked must be a count (3), a percentage from 0% to 100% "
                                       "(50%) or infinite; found '{}'",
                                       a->value)});
    }
  }
  for (const Element& child : e.children) {
    check_numbers(child, errors);
  }
}

std::optional<Duration> seconds_of(const Element& e, std::string_view name) {
  std::vector<Diagnostic> checked_at_load;
  return xml::AttributeReader(e, checked_at_load).seconds(name);
}

/// The names a script uses, against the roster and plans it runs with: a RAP that does not exist,
/// a plan template or a role label that is not there, each at the attribute, with a did-you-mean.
void check_names(const Element& root, const top::Roster& roster, const top::PlanLibrary& plans,
                 std::vector<Diagnostic>& errors) {
  std::vector<std::string> rap_ids;
  for (const auto& rap : roster.raps()) {
    rap_ids.push_back(rap.id);
  }
  std::vector<std::string> templates;
  for (const auto& plan : plans.templates()) {
    templates.push_back(plan.name);
  }
  auto rap = [&](const Element& e, std::string_view name) {
    const auto* a = e.attribute(name);
    if (a == nullptr || roster.find_rap(a->value) != nullptr) {
      return;
    }
    const auto best = did_you_mean(a->value, rap_ids);
    errors.push_back({a->value_where, fmt::format("no RAP '{}' in the roster{}", a->value,
                                                  best ? fmt::format("; did you mean '{}'?", *best)
                                                       : std::string())});
  };
  for (const Element& step : root.children) {
    rap(step, "Rap");
    rap(step, "To");
    if (step.name == "Rap") {
      rap(step, "Id");
    }
    const auto* plan_attr = step.attribute("Plan");
    if (plan_attr == nullptr) {
      continue;
    }
    // "Fight Fire[location=b3]": the template's name is what comes before the binding.
    const std::string name = plan_attr->value.substr(0, plan_attr->value.find('['));
    const top::PlanTemplate* plan = plans.find(name);
    if (plan == nullptr) {
      const auto best = did_you_mean(name, templates);
      errors.push_back(
          {plan_attr->value_where,
           fmt::format("no plan '{}' in the plans{}", name,
                       best ? fmt::format("; did you mean '{}'?", *best) : std::string())});
      continue;
    }
    const auto* role_attr = step.attribute("Role");
    if (role_attr != nullptr && !plan->role_index(role_attr->value)) {
      std::vector<std::string> labels;
      for (const auto& r : plan->roles) {
        labels.push_back(r.label);
      }
      const auto best = did_you_mean(role_attr->value, labels);
      errors.push_back(
          {role_attr->value_where,
           fmt::format("plan '{}' has no role '{}'{}", name, role_attr->value,
                       best ? fmt::format("; did you mean '{}'?", *best)
                            : fmt::format("; its roles are {}", fmt::join(labels, ", ")))});
    }
  }
}

/// Log lines of the proxies (role allocation, plans ending), with the simulated time.
class TraceLog final : public LogSink {
 public:
  struct Line {
    TimePoint at;
    std::string text;
  };
  void write(LogLevel level, std::string_view proxy, std::string_view text) override {
    if (level == LogLevel::Debug) {
      return;  // what passes between proxies shows as messages; what it changes, as state
    }
    lines.push_back({clock ? clock() : TimePoint{}, fmt::format("{}: {}", proxy, text)});
  }
  std::function<TimePoint()> clock;
  std::vector<Line> lines;
};

std::string plan_state(const state::PlanInstance& p) {
  return p.active() ? std::string("active") : std::string(to_string(*p.ended));
}

/// What the team believes now: each plan's state (active if any proxy has it active) and when it
/// started, and who holds each role (by the holders' own proxies) since when.
struct Snapshot {
  struct Plan {
    std::string state;
    TimePoint started{};
  };
  std::map<std::string, Plan> plans;
  std::map<std::pair<std::string, std::string>, TimePoint> held;  // (role "plan/label", RAP)

  static Snapshot of(proxy::SimulatedTeam& team) {
    Snapshot s;
    for (const auto& proxy : team.proxies()) {
      for (const auto& [id, instance] : proxy->plans()) {
        auto [it, fresh] = s.plans.emplace(id, Plan{plan_state(instance), instance.started_at});
        if (!fresh) {
          if (instance.active()) {
            it->second.state = "active";
          }
          it->second.started = std::min(it->second.started, instance.started_at);
        }
      }
      for (const auto& role : proxy->roles_held()) {
        TimePoint since{};
        if (const auto* instance = proxy->plan(role.plan)) {
          if (const auto index = instance->role_index(role.label)) {
            since = instance->roles[*index].assigned_at;
          }
        }
        s.held.emplace(std::pair{role.str(), proxy->id()}, since);
      }
    }
    return s;
  }
};

class ScriptRun {
 public:
  ScriptRun(const fs::path& script_file, std::shared_ptr<const top::PlanLibrary> plans,
            std::shared_ptr<const top::Roster> roster, const TeamScriptOptions& options)
      : script_file_(script_file.string()),
        plans_(std::move(plans)),
        roster_(std::move(roster)),
        options_(options) {}

  void run(const Element& root, TeamScriptResult& result) {
    HarnessOptions harness;
    harness.team.trace = true;
    harness.team.log = &log_;
    harness.settle_limit = options_.settle_limit;
    // Every RAP is scripted, whatever adapter its roster entry names: this run has no domain.
    harness.adapters = [](const top::RapSpec&) -> std::unique_ptr<RapAdapter> {
      return std::make_unique<ScriptedRap>();
    };
    if (const Element* setup = root.first_child("Setup")) {
      std::vector<Diagnostic> checked_at_load;
      xml::AttributeReader reader(*setup, checked_at_load);
      if (const auto seed = reader.integer("Seed", {.min = 0})) {
        harness.team.seed = static_cast<std::uint64_t>(*seed);
      }
      if (const auto latency = reader.seconds("Latency")) {
        harness.team.link.latency = *latency;
      }
      if (const auto loss = reader.real("Loss", {.min = 0, .max = 1})) {
        harness.team.link.loss = *loss;
      }
      if (const auto* a = setup->attribute("MaxAsked")) {
        harness.team.params.max_asked = *top::MaxAsked::parse(a->value);
      }
    }
    if (options_.seed) {
      harness.team.seed = *options_.seed;
    }
    team_ = std::make_unique<TeamHarness>(plans_, roster_, harness);
    log_.clock = [this] { return team_->now(); };
    emit_changes();
    std::size_t steps = 0;
    for (const Element& step : root.children) {
      if (step.name == "Setup") {
        continue;
      }
      ++steps;
      try {
        perform(step, result);
      } catch (const std::exception& e) {
        result.problems.push_back(fmt::format("{}: {}", step.where.str(), e.what()));
      }
      emit_changes();
    }
    summarise(steps, result);
  }

 private:
  void line(TimePoint at, const std::string& text) {
    if (options_.trace) {
      options_.trace(fmt::format("{:>10.3f}s  {}", to_seconds(at), text));
    }
  }

  // Everything that happened since the last call, in time order: the proxies' log lines and the
  // messages, then what changed in plans and roles.
  void emit_changes() {
    const auto& trace = team_->team().transport().trace();
    struct Event {
      TimePoint at;
      std::string text;
    };
    std::vector<Event> events;
    for (; log_seen_ < log_.lines.size(); ++log_seen_) {
      events.push_back({log_.lines[log_seen_].at, log_.lines[log_seen_].text});
    }
    for (; messages_seen_ < trace.size(); ++messages_seen_) {
      const auto& m = trace[messages_seen_];
      events.push_back({m.at, fmt::format("message {} -> {}: {} {}{}", m.from, m.to,
                                          to_string(m.type), m.subject, m.lost ? " (lost)" : "")});
    }
    // Plans and roles at the time they changed where the proxies know it (a plan's start, a
    // role's assignment), else at the end of the step.
    const Snapshot now = Snapshot::of(team_->team());
    for (const auto& [plan, p] : now.plans) {
      const auto before = last_.plans.find(plan);
      if (before == last_.plans.end()) {
        events.push_back(
            {p.started, fmt::format("plan {} {}", plan,
                                    p.state == "active" ? "established" : "known as " + p.state)});
      } else if (before->second.state != p.state) {
        events.push_back({team_->now(),
                          fmt::format("plan {} {}", plan,
                                      p.state == "active" ? "active again" : "ended: " + p.state)});
      }
    }
    for (const auto& [who, since] : last_.held) {
      if (!now.held.contains(who)) {
        events.push_back(
            {team_->now(), fmt::format("role {} released by {}", who.first, who.second)});
      }
    }
    for (const auto& [who, since] : now.held) {
      if (!last_.held.contains(who)) {
        events.push_back({since, fmt::format("role {} held by {}", who.first, who.second)});
      }
    }
    std::stable_sort(events.begin(), events.end(),
                     [](const Event& a, const Event& b) { return a.at < b.at; });
    for (const auto& e : events) {
      line(e.at, e.text);
    }
    last_ = now;
  }

  void perform(const Element& step, TeamScriptResult& result) {
    TeamHarness& team = *team_;
    const std::string& name = step.name;
    auto problem = [&](const std::string& text) {
      result.problems.push_back(fmt::format("{}: {}", step.where.str(), text));
    };
    auto role = [&] { return RoleRef{attr(step, "Plan"), attr(step, "Role")}; };
    if (name == "Rap") {
      const std::string answers = attr(step, "Answers");
      const auto answer = answers == "accept"   ? ScriptedRap::Answer::Accept
                          : answers == "reject" ? ScriptedRap::Answer::Reject
                                                : ScriptedRap::Answer::Silent;
      team.rap(attr(step, "Id"))
          .answer_offers(answer, seconds_of(step, "Delay").value_or(Duration{}));
      line(team.now(), fmt::format("script: {} answers {}", attr(step, "Id"), answers));
    } else if (name == "Sense") {
      Belief belief(attr(step, "Class"), attr(step, "Id"));
      for (const Element& field : step.children) {
        auto value = field_value(attr(field, "Value"), attr(field, "Type"));
        if (!value) {
          problem(fmt::format("'{}' is not a {}", attr(field, "Value"), attr(field, "Type")));
          return;
        }
        belief.set(attr(field, "Name"), std::move(*value));
      }
      std::vector<std::string> fields;
      for (const auto& f : belief.fields()) {
        fields.push_back(fmt::format("{}={}", f.name, to_text(f.value)));
      }
      line(team.now(), fmt::format("script: {} senses {} {} ({})", attr(step, "Rap"), belief.cls(),
                                   belief.id(), fmt::join(fields, ", ")));
      team.sense(attr(step, "Rap"), std::move(belief));
    } else if (name == "Advance") {
      const Duration d = seconds_of(step, "Seconds").value_or(Duration{});
      team.advance(d);
    } else if (name == "Settle") {
      if (!team.settle()) {
        problem(
            "the team never went idle (a role keeps circulating, or a RAP keeps the team "
            "busy): use <Advance> instead");
      }
    } else if (name == "Fail") {
      line(team.now(), fmt::format("script: {} fails", attr(step, "Rap")));
      team.rap(attr(step, "Rap"))
          .fail(attr(step, "Reason").empty() ? "failed" : attr(step, "Reason"));
    } else if (name == "GiveUp") {
      line(team.now(), fmt::format("script: {} gives up {}", attr(step, "Rap"), role().str()));
      team.rap(attr(step, "Rap")).give_up(role());
    } else if (name == "Done") {
      line(team.now(), fmt::format("script: {} is done with {}", attr(step, "Rap"), role().str()));
      team.rap(attr(step, "Rap")).done(role());
    } else if (name == "Drop") {
      line(team.now(), fmt::format("script: {} drops {}", attr(step, "Rap"), role().str()));
      team.rap(attr(step, "Rap")).drop(role());
    } else if (name == "Assign") {
      line(team.now(), fmt::format("script: {} assigns {} to {}", attr(step, "Rap"), role().str(),
                                   attr(step, "To")));
      team.rap(attr(step, "Rap")).assign(role(), attr(step, "To"));
    } else if (name == "Answer") {
      ScriptedRap& rap = team.rap(attr(step, "Rap"));
      const auto& offers = rap.offers();
      auto open = std::find_if(offers.begin(), offers.end(), [](const ScriptedRap::Offer& o) {
        return !o.answered && !o.withdrawn;
      });
      if (open == offers.end()) {
        problem(fmt::format("{} has no offer waiting for an answer", attr(step, "Rap")));
        return;
      }
      const std::string accept = attr(step, "Accept");
      const bool yes = accept == "true" || accept == "1";
      line(team.now(), fmt::format("script: {} {} {}", attr(step, "Rap"),
                                   yes ? "accepts" : "rejects", open->role.role.str()));
      rap.answer(open->id, yes);
    }
  }

  void summarise(std::size_t steps, TeamScriptResult& result) {
    TeamHarness& team = *team_;
    const auto& counters = team.team().transport().counters();
    nlohmann::json by_type = nlohmann::json::object();
    for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
      const auto type = static_cast<MessageType>(t);
      if (const auto n = counters.sent_of(type); n > 0) {
        by_type[std::string(to_string(type))] = n;
      }
    }
    const Snapshot now = Snapshot::of(team.team());
    nlohmann::json plans = nlohmann::json::array();
    for (const auto& [plan, p] : now.plans) {
      plans.push_back({{"plan", plan}, {"state", p.state}});
    }
    nlohmann::json roles = nlohmann::json::array();
    for (const auto& [who, since] : now.held) {
      const auto& [role, rap] = who;
      const auto slash = role.rfind('/');
      roles.push_back(
          {{"plan", role.substr(0, slash)}, {"role", role.substr(slash + 1)}, {"holder", rap}});
    }
    nlohmann::json raps = nlohmann::json::array();
    std::string text = fmt::format("team script {}: {} steps, {:.3f} simulated seconds\n",
                                   script_file_, steps, to_seconds(team.now()));
    text += fmt::format("  messages sent  {}\n", counters.total_sent());
    for (const auto& [type, n] : by_type.items()) {
      text += fmt::format("    {:<24} {}\n", type, n.get<std::uint64_t>());
    }
    text += fmt::format("  plans          {}\n", now.plans.size());
    for (const auto& [plan, p] : now.plans) {
      text += fmt::format("    {:<40} {}\n", plan, p.state);
    }
    text += "  RAPs (offers, accepted, rejected; roles held)\n";
    for (const auto& spec : roster_->raps()) {
      ScriptedRap& rap = team.rap(spec.id);
      std::size_t accepted = 0;
      std::size_t rejected = 0;
      for (const auto& o : rap.offers()) {
        accepted += o.answered == std::optional<bool>(true) ? 1 : 0;
        rejected += o.answered == std::optional<bool>(false) ? 1 : 0;
      }
      // What its proxy believes it holds (the scripted RAP's own record keeps a role told to it
      // until it is revoked, and a role it finished is not always revoked).
      std::vector<std::string> holding;
      for (const auto& role : team.proxy(spec.id).roles_held()) {
        holding.push_back(role.str());
      }
      raps.push_back({{"id", spec.id},
                      {"offers", rap.offers().size()},
                      {"accepted", accepted},
                      {"rejected", rejected},
                      {"holding", holding}});
      text += fmt::format("    {:<20} {}, {}, {}; {}\n", spec.id, rap.offers().size(), accepted,
                          rejected,
                          holding.empty() ? "none" : fmt::format("{}", fmt::join(holding, ", ")));
    }
    for (const auto& p : result.problems) {
      text += fmt::format("  problem: {}\n", p);
    }
    const nlohmann::json summary = {{"script", script_file_},
                                    {"steps", steps},
                                    {"simulated_seconds", to_seconds(team.now())},
                                    {"messages", counters.total_sent()},
                                    {"messages_by_type", by_type},
                                    {"plans_known", plans},
                                    {"roles", roles},
                                    {"raps", raps},
                                    {"problems", result.problems}};
    result.summary_json = summary.dump();
    result.summary_text = text;
  }

  std::string script_file_;
  std::shared_ptr<const top::PlanLibrary> plans_;
  std::shared_ptr<const top::Roster> roster_;
  const TeamScriptOptions& options_;
  TraceLog log_;
  std::unique_ptr<TeamHarness> team_;
  std::size_t log_seen_ = 0;
  std::size_t messages_seen_ = 0;
  Snapshot last_;
};

std::optional<xml::Document> load_script(const fs::path& script, std::vector<Diagnostic>& errors) {
  xml::ParseOptions options;
  options.schema = &team_script_schema();
  auto document = xml::parse_file(script, options);
  if (!document.ok()) {
    errors.insert(errors.end(), document.errors.begin(), document.errors.end());
    return std::nullopt;
  }
  check_numbers(document.value->root, errors);
  if (!errors.empty()) {
    return std::nullopt;
  }
  return std::move(*document.value);
}

}  // namespace

std::vector<Diagnostic> check_team_script(const fs::path& script) {
  std::vector<Diagnostic> errors;
  (void)load_script(script, errors);
  return errors;
}

TeamScriptResult run_team_script(const fs::path& roster_file, const std::vector<fs::path>& plans,
                                 const fs::path& script, const TeamScriptOptions& options) {
  TeamScriptResult result;
  auto roster = top::load_roster(roster_file);
  if (!roster.ok()) {
    result.errors = std::move(roster.errors);
  }
  const auto files = top::plan_files(plans);
  if (files.empty()) {
    result.errors.push_back(
        {SourceLocation{plans.empty() ? std::string("--plans") : plans.front().string(), 0, 0},
         "no plan file (<TeamPlanTemplate> or <TeamPlans>) to run"});
  }
  auto library = files.empty() ? Loaded<top::PlanLibrary>{} : top::load_plans(files);
  if (!files.empty() && !library.ok()) {
    result.errors.insert(result.errors.end(), library.errors.begin(), library.errors.end());
  }
  auto document = load_script(script, result.errors);
  if (!result.errors.empty()) {
    return result;
  }
  result.errors = top::check_plans_against_roster(*library.value, *roster.value);
  check_names(document->root, *roster.value, *library.value, result.errors);
  if (!result.errors.empty()) {
    return result;
  }
  auto roster_copy = std::make_shared<const top::Roster>(std::move(*roster.value));
  auto plans_copy = std::make_shared<const top::PlanLibrary>(std::move(*library.value));
  ScriptRun run(script, plans_copy, roster_copy, options);
  run.run(document->root, result);
  return result;
}

}  // namespace rapteam::testing
