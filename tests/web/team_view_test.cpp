// The team view's content (issue 15, "allocation tasks with their asked sets and levels", "fed by
// the proxy's rule-firing events"), on the deterministic in-process transport and the simulated
// clock: what web::team_view_json says of a proxy's tasks is seed 003's asked(r) at its level, and
// a proxy's EventObserver hears every input it handled with the messages that input sent.
#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <rapteam/web/team_view.hpp>

#include "../runtime/proxy/rescue_team.hpp"

namespace rapteam::testing {
namespace {

using nlohmann::json;

json view_of(TeamHarness& team, std::string_view id, const web::MessageLog* messages = nullptr) {
  const auto& p = team.team().proxy(id);
  return json::parse(web::team_view_json(p, to_seconds(team.team().executor().now()), messages));
}

class TeamView : public PlanTest {};

// MaxAsked 100% with no escalation (MaxMetaLevel 1) and every brigade busy: the role goes round
// the capable brigades most capable first (Algorithm 3), each proxy that holds its allocation
// role adding itself, and stays with the last one, which has asked them all at level 1.
TEST_F(TeamView, ATasksAskedSetIsTheRapsAskedAtItsLevelInTheOrderAsked) {
  HarnessOptions options;
  options.team.trace = true;
  load(rescue_roster("100%\" MaxMetaLevel=\"1"), kFightFire, options);
  sense("brigade-1", fire("b1"));
  sense("brigade-2", fire("b2"));
  sense("brigade-3", fire("b3"));
  settle();
  sense("observer", fire("b9"));
  settle();
  json holder_task;
  std::string holder;
  for (const char* id : {"observer", "brigade-1", "brigade-2", "brigade-3", "chief"}) {
    const json view = view_of(team(), id);
    EXPECT_EQ(view["proxy"], id);
    for (const auto& t : view["tasks"]) {
      if (t["role"] == "Fight Fire[location=b9]/Primary") {
        EXPECT_TRUE(holder.empty()) << "two proxies hold the task: " << holder << ", " << id;
        holder = id;
        holder_task = t;
      }
    }
  }
  ASSERT_FALSE(holder.empty()) << "no proxy holds the allocation task of b9";
  EXPECT_EQ(holder, "brigade-3");
  EXPECT_EQ(holder_task["level"], 1);
  EXPECT_EQ(holder_task["stage"], "waiting");
  EXPECT_EQ(holder_task["asked"], (json{"observer", "brigade-1", "brigade-2", "brigade-3"}));
  // What the view says is what the proxy holds.
  const auto tasks = team().team().proxy(holder).tasks();
  ASSERT_EQ(tasks.size(), 1U);
  EXPECT_EQ(holder_task["asked"], json(tasks.front().asked));
  EXPECT_EQ(holder_task["level"], tasks.front().level);
}

// Every input a proxy handled reaches its observer once, after its rules fired: the messages it
// delivered are those the transport delivered to it, and the messages it says were sent are
// those the proxy sent, in order.
struct Recorder final : proxy::EventObserver {
  std::vector<proxy::Event> events;
  std::vector<Message> sent;
  void handled(const proxy::Event& event, const std::vector<Message>& out) override {
    events.push_back(event);
    sent.insert(sent.end(), out.begin(), out.end());
  }
};

TEST_F(TeamView, AProxysObserverHearsEveryInputItHandledWithTheMessagesItSent) {
  Recorder recorder;
  HarnessOptions options;
  options.team.trace = true;
  options.team.observers = [&](const top::RapSpec& spec) -> proxy::EventObserver* {
    return spec.id == "brigade-2" ? &recorder : nullptr;
  };
  load(rescue_roster(), kFightFire, options);
  sense("brigade-2", fire("b3"));
  settle();
  ASSERT_FALSE(recorder.events.empty());
  EXPECT_EQ(recorder.events.front().kind, proxy::Event::Kind::Injected);  // what it sensed
  std::vector<std::string> delivered;
  std::vector<std::string> from_it;
  for (const auto& e : team().team().transport().trace()) {
    const std::string what = e.from + "->" + e.to + " " + std::string(to_string(e.type));
    if (e.to == "brigade-2" && !e.lost) {
      delivered.push_back(what);
    }
    if (e.from == "brigade-2") {
      from_it.push_back(what);
    }
  }
  std::vector<std::string> heard;
  for (const auto& e : recorder.events) {
    if (e.kind == proxy::Event::Kind::Message) {
      ASSERT_TRUE(e.message);
      heard.push_back(e.message->from + "->" + e.message->to + " " +
                      std::string(to_string(e.message->type())));
    }
  }
  std::vector<std::string> said;
  for (const auto& m : recorder.sent) {
    said.push_back(m.from + "->" + m.to + " " + std::string(to_string(m.type())));
  }
  EXPECT_EQ(heard, delivered);
  EXPECT_EQ(said, from_it);
  EXPECT_FALSE(said.empty());
  // Times are the proxy's clock, in order.
  EXPECT_TRUE(std::is_sorted(recorder.events.begin(), recorder.events.end(),
                             [](const auto& a, const auto& b) { return a.at < b.at; }));
}

TEST_F(TeamView, TheLastMessagesAreTheLogGivenNewestLast) {
  load(rescue_roster(), kFightFire);
  web::MessageLog log;
  log.keep = 2;
  log.add("one");
  log.add("two");
  log.add("three");
  EXPECT_EQ(view_of(team(), "chief", &log)["messages"], (json{"two", "three"}));
  EXPECT_EQ(view_of(team(), "chief")["messages"], json::array());
}

}  // namespace
}  // namespace rapteam::testing
