// Example 01 - the tele-actor (seed 001): a crowd of people deciding, step by step, where a
// person in the field goes next.
//
// What it teaches:
//   - A coordination role that needs a spatial decision ("which door now?") is filled by a crowd
//     RAP: one RAP made of many voters (Adapter="sdv.crowd", rapteam::sdv_adapter::CrowdRap). Its
//     roster entry configures it; the program adds only what it alone knows, the doors in view.
//   - The crowd answers with the majority consensus region, posted as a Consensus belief. That
//     belief ends the "Decide Direction" plan and starts "Walk" bound to the chosen door
//     (tele-actor.xml): the plans, not the program, connect the decision to the action.
//   - Leadership (seeds 001 and 000): simulated leaders vote early and well, followers copy the
//     emerging consensus, noise voters click anywhere; after a sequence of voting images the
//     scores rank the leaders first.
//   - Persistence: scores live in SQLite. Halfway through, the team is torn down and a new one
//     starts on the same file; the scores carry on where they were.
//
// Run: rapteam_example_tele_actor [OUTPUT_DIR]. Deterministic; a few seconds. It prints a table
// per voting image and the final ranking, and writes OUTPUT_DIR/tele-actor.svg (the last voting
// image) and OUTPUT_DIR/tele-actor.sqlite. Exit status 1 if the run does not look as it should.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <rapteam/core/lifetime.hpp>
#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/sdv/store.hpp>
#include <rapteam/sdv_adapter/crowd_rap.hpp>
#include <rapteam/sdv_adapter/decision_svg.hpp>
#include <rapteam/sdv_adapter/roster_options.hpp>
#include <rapteam/sdv_adapter/simulated_crowd.hpp>
#include <rapteam/top/loader.hpp>

namespace {

using namespace rapteam;
using sdv_adapter::Candidate;
using sdv_adapter::CrowdRap;
using sdv_adapter::Decision;

constexpr int kSteps = 12;     // voting images in the whole visit
constexpr int kRestartAt = 7;  // the first step of the second team
constexpr std::uint64_t kSeed = 2003;

// The lab the tele-actor visits: at every step three doors are in view, one of them worth
// walking through (what the leaders in the audience see at once).
class Lab {
 public:
  struct Scene {
    std::vector<Candidate> doors;
    std::string interesting;
  };

  const Scene& scene(std::int64_t step) {
    auto [it, fresh] = scenes_.try_emplace(step);
    if (fresh) {
      std::mt19937_64 engine(kSeed * 1000 + static_cast<std::uint64_t>(step));
      const auto u = [&](double lo, double hi) {
        return lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53;
      };
      it->second.doors = {{"left", {u(30, 90), u(100, 190)}, {}},
                          {"ahead", {u(130, 190), u(40, 110)}, {}},
                          {"right", {u(230, 290), u(100, 190)}, {}}};
      it->second.interesting = it->second.doors[static_cast<std::size_t>(u(0, 3))].name;
    }
    return it->second;
  }
  sdv::Point interesting_door(std::int64_t step) {
    const Scene& s = scene(step);
    for (const Candidate& d : s.doors) {
      if (d.name == s.interesting) {
        return d.at;
      }
    }
    return {160, 120};
  }

 private:
  std::map<std::int64_t, Scene> scenes_;
};

std::int64_t step_of(const RoleInfo& role) {
  for (const Field& f : role.binding) {
    if (f.name == "step") {
      return std::get<std::int64_t>(f.value);
    }
  }
  return 0;
}

Belief step_belief(std::int64_t step) {
  return Belief("Step", "step-" + std::to_string(step)).set("step", step).set("decided", false);
}

// The tele-actor: takes the Walk role, walks for 10 s, says it arrived and sends the next image.
class TeleActorRap final : public RapAdapter {
 public:
  TeleActorRap(std::int64_t last_step, std::vector<std::string>& path)
      : last_step_(last_step), path_(path) {}
  void attach(RapContext& context) override { context_ = &context; }
  void offer(OfferId offer, const RoleInfo& role) override {
    context_->answer(offer, role.capability == "Walk");
  }
  void assigned(const RoleInfo& role) override {
    if (role.capability != "Walk") {
      return;
    }
    std::string direction;
    for (const Field& f : role.binding) {
      if (f.name == "direction") {
        direction = std::get<std::string>(f.value);
      }
    }
    path_.push_back(direction);
    const std::int64_t step = step_of(role);
    context_->executor().schedule_after(
        seconds(10), lifetime_.guard([this, role, step, direction](TeleActorRap&) {
          context_->observe(Belief("Arrival", "step-" + std::to_string(step))
                                .set("step", step)
                                .set("direction", direction)
                                .set("arrived", true));
          context_->done(role.role);
          if (step < last_step_) {
            context_->observe(step_belief(step + 1));  // the next voting image
          }
        }));
  }
  void revoked(const RoleInfo&, RevokeReason) override {}

 private:
  RapContext* context_ = nullptr;
  std::int64_t last_step_;
  std::vector<std::string>& path_;
  Lifetime<TeleActorRap> lifetime_{*this};  // a pending arrival does nothing once it is gone
};

// Keeps every decision the audience makes.
struct Decisions final : sdv_adapter::CrowdListener {
  void period_closed(CrowdRap&, const Decision& d) override { all.push_back(d); }
  std::vector<Decision> all;
};

struct LoadedTeam {
  std::shared_ptr<const top::PlanLibrary> plans;
  std::shared_ptr<const top::Roster> roster;
};

bool load(const std::filesystem::path& dir, LoadedTeam& out) {
  auto plans = top::load_plans({dir / "tele-actor.xml"});
  auto roster = top::load_roster(dir / "tele-actor-roster.xml");
  bool ok = true;
  for (const auto* errors : {&plans.errors, &roster.errors}) {
    for (const auto& d : *errors) {
      std::fprintf(stderr, "%s\n", d.str().c_str());
      ok = false;
    }
  }
  if (!ok || !plans || !roster) {
    return false;
  }
  for (const auto& d : top::check_plans_against_roster(plans.get(), roster.get())) {
    std::fprintf(stderr, "%s\n", d.str().c_str());
    ok = false;
  }
  out.plans = std::make_shared<const top::PlanLibrary>(std::move(plans.get()));
  out.roster = std::make_shared<const top::Roster>(std::move(roster.get()));
  return ok;
}

struct Session {
  std::vector<Decision> decisions;
  std::vector<std::pair<std::string, sdv::LeadershipScore>> ranking;
  // What the store gave the team when it started: the board of the sessions before.
  std::vector<std::pair<std::string, sdv::LeadershipScore>> restored;
  std::size_t restored_images = 0;
  std::map<std::string, sdv_adapter::VoterKind> kinds;
  std::vector<std::string> path;
  std::string svg;
  bool idle = false;
};

// One team from the roster and plans, run from step `first` to step `last`; the audience's
// scores are read from and written to `store_file`.
Session run_team(const LoadedTeam& loaded, Lab& lab, const std::filesystem::path& store_file,
                 std::int64_t first, std::int64_t last) {
  Session out;
  Decisions decisions;
  std::unique_ptr<sdv_adapter::SimulatedCrowd> voters;  // declared before the team: outlives it
  CrowdRap* audience = nullptr;
  auto store = std::make_shared<sdv::SdvStore>(store_file);

  // The adapters this program knows, each under the name a roster gives it: the sdv component's
  // crowd (its manifest, but a maker of ours: only we know the doors in view) and our actor.
  proxy::AdapterRegistry adapters;
  sdv_adapter::register_adapters(adapters);
  adapters.replace_maker(
      sdv_adapter::kCrowdAdapter,
      [&](const top::RapSpec& spec,
          const std::shared_ptr<const top::Roster>&) -> std::unique_ptr<RapAdapter> {
        sdv_adapter::CrowdRapOptions options = sdv_adapter::crowd_rap_options(spec);
        options.store = store;
        // The doors in view are what the decision is about; only the program knows them.
        options.decision("DecideDirection")->candidates = [&lab](const RoleInfo& role) {
          return lab.scene(step_of(role)).doors;
        };
        auto rap = std::make_unique<CrowdRap>(std::move(options));
        audience = rap.get();
        return rap;
      });
  adapters.add({.name = "tele-actor", .doc = "the actor who walks the lab", .parameters = {}},
               [&](const top::RapSpec&, const std::shared_ptr<const top::Roster>&) {
                 return std::make_unique<TeleActorRap>(last, out.path);
               });
  proxy::SimulatedTeam team(loaded.plans, loaded.roster, adapters.factory(loaded.roster));

  sdv_adapter::SimulatedCrowdOptions crowd;
  crowd.seed = kSeed + static_cast<std::uint64_t>(first);
  crowd.leaders = 3;
  crowd.followers = 12;
  crowd.noise = 5;
  voters = std::make_unique<sdv_adapter::SimulatedCrowd>(
      *audience, crowd,
      [&lab](const sdv_adapter::OpenPeriod& p) { return lab.interesting_door(step_of(p.role)); });
  audience->listen(decisions);
  for (const auto& v : voters->voters()) {
    out.kinds[v.id] = v.kind;
  }

  out.restored = audience->leadership().ranking();
  out.restored_images = audience->leadership().images();
  if (first > 1) {
    std::printf("\n-- the team stops; a new team starts on %s --\n", store_file.filename().c_str());
    std::printf("restored: %zu voting images, %zu voters; best:", out.restored_images,
                out.restored.size());
    for (std::size_t i = 0; i < 3 && i < out.restored.size(); ++i) {
      std::printf(" %s %.3f", out.restored[i].first.c_str(), out.restored[i].second.low_pass);
    }
    std::printf("\n\n");
  }

  team.start();
  team.sense("tele-actor", step_belief(first));
  out.idle = team.run_until_idle(5'000'000);

  out.decisions = decisions.all;
  out.ranking = audience->leadership().ranking();
  if (!decisions.all.empty()) {
    const Decision& d = decisions.all.back();
    out.svg = sdv_adapter::render_decision_svg(d, audience->options().analysis.session,
                                               lab.scene(step_of(d.role)).doors);
  }
  audience->unlisten(decisions);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = TELE_ACTOR_DIR;
  const std::filesystem::path out_dir = argc > 1 ? argv[1] : ".";
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  LoadedTeam loaded;
  if (!load(dir, loaded)) {
    return 1;
  }
  const std::filesystem::path store_file = out_dir / "tele-actor.sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(store_file.string() + suffix, ec);  // a fresh visit every run
  }

  Lab lab;
  std::printf(
      "Tele-actor: %d voting images of 30 s; 20 voters (3 leaders, 12 followers, 5 noise)\n\n",
      kSteps);
  std::printf("step  voters  regions  majority votes  chose   interesting  D_k\n");
  std::vector<Session> sessions;
  int right = 0;
  int decided = 0;
  const auto report = [&](const Session& s) {
    for (const Decision& d : s.decisions) {
      const std::int64_t step = step_of(d.role);
      const std::string chose = d.choice ? d.choice->name : "-";
      const std::string& interesting = lab.scene(step).interesting;
      right += chose == interesting;
      decided += d.decided();
      std::printf("%4lld  %6zu  %7zu  %14d  %-6s  %-11s  %.2f\n", static_cast<long long>(step),
                  d.voters(), d.outcome.consensus.regions.size(),
                  d.majority ? d.majority->votes : 0, chose.c_str(), interesting.c_str(),
                  d.outcome.consensus.collaboration);
    }
  };
  sessions.push_back(run_team(loaded, lab, store_file, 1, kRestartAt - 1));
  report(sessions.back());
  sessions.push_back(run_team(loaded, lab, store_file, kRestartAt, kSteps));
  report(sessions.back());

  const Session& final = sessions.back();
  std::printf("\nThe crowd chose the interesting door %d times out of %d.\n", right, kSteps);
  std::printf(
      "\nVoters ranked by leadership after %d images (low-pass, seed 000, alpha 0.1;"
      " moving average, seed 001, l = 10):\n",
      kSteps);
  std::printf("rank  voter         kind      low-pass  moving-avg  images\n");
  int rank = 0;
  for (const auto& [voter, score] : final.ranking) {
    std::printf("%4d  %-12s  %-8s  %8.3f  %10.3f  %6zu\n", ++rank, voter.c_str(),
                std::string(sdv_adapter::to_string(final.kinds.at(voter))).c_str(), score.low_pass,
                score.moving_average, score.images_voted);
  }

  const std::filesystem::path svg = out_dir / "tele-actor.svg";
  std::ofstream(svg) << final.svg;
  std::printf("\nwrote %s (voting image %d) and %s\n", svg.c_str(), kSteps, store_file.c_str());

  // What a run must show; the smoke test fails otherwise.
  bool ok = sessions[0].idle && sessions[1].idle && decided == kSteps &&
            sessions[0].path.size() + sessions[1].path.size() == kSteps;
  // The second team starts with exactly the board the first one left.
  ok = ok && sessions[0].restored.empty() &&
       sessions[1].restored_images == static_cast<std::size_t>(kRestartAt - 1) &&
       sessions[1].restored.size() == sessions[0].ranking.size();
  for (std::size_t i = 0; ok && i < sessions[1].restored.size(); ++i) {
    const auto& [voter, score] = sessions[1].restored[i];
    const auto& [voter_before, score_before] = sessions[0].ranking[i];
    ok = voter == voter_before && std::abs(score.low_pass - score_before.low_pass) < 1e-12 &&
         std::abs(score.moving_average - score_before.moving_average) < 1e-12;
  }
  for (int i = 0; i < 3 && i < static_cast<int>(final.ranking.size()); ++i) {
    ok = ok && final.kinds.at(final.ranking[i].first) == sdv_adapter::VoterKind::leader;
  }
  if (!ok) {
    std::fprintf(stderr, "tele-actor: the run did not go as it should (see above)\n");
    return 1;
  }
  return 0;
}
