// Example 02 - Tele-Twister (seed 000, section V): two teams of online voters take turns choosing
// the moves of two human players on a Twister mat; the majority move is applied.
//
// What it teaches:
//   - Two crowd RAPs in one team, each filling its own coordination role (ChooseRedMove,
//     ChooseBlueMove), configured entirely by the roster: image size, period, the Move belief they
//     post and the sixteen circles a decision can name (Parameter "candidates").
//   - A decision that drives a joint action: the Move belief starts "Apply Move", whose two roles
//     (one per twister) start together under an AND constraint (tele-twister.xml).
//   - Two crowds sharing one SQLite store, each with its own leadership board, and the paper's
//     observation: the team that agrees faster (higher average score) tends to win the round.
//
// The game: four colours in columns, rows 1-4; the red twister stands at the bottom of the mat,
// the blue one at the top. Each turn the referee's spinner calls a limb and the turn's team picks
// the circle both twisters must put it on. The further apart a twister's hands and feet, the
// likelier it falls. Leaders pick the circle that strains the other twister most and their own
// least; followers copy the emerging consensus; noise voters click anywhere. The blue team's
// leaders are less sure of themselves than the red team's.
//
// Run: rapteam_example_tele_twister [OUTPUT_DIR]. Deterministic; a few seconds. It prints each
// round and the teams' scores, and writes OUTPUT_DIR/tele-twister.svg (a voting image) and
// OUTPUT_DIR/tele-twister.sqlite. Exit status 1 if the run does not look as it should.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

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

constexpr int kRounds = 5;
constexpr int kMaxMoves = 20;
constexpr std::uint64_t kSeed = 2003'09'26;  // the field test of seed 000, Fig. 6
// The fall model (Game::fall_chance): a logistic in the twister's stretch, in circle spacings.
constexpr double kMaxFallChance = 0.2;
constexpr double kFallMidpoint = 4.0;
constexpr double kFallWidth = 0.3;
constexpr double kFatiguePerMove = 0.005;

enum Player { kRed = 0, kBlue = 1 };
const char* const kPlayerName[] = {"red", "blue"};
const char* const kLimbs[] = {"left-hand", "right-hand", "left-foot", "right-foot"};
const char* const kColours[] = {"red", "blue", "yellow", "green"};

struct Spot {
  int col = 0;  // colour
  int row = 0;  // 0 at the top of the mat
};

std::string circle_name(Spot s) {
  return std::string(kColours[s.col]) + "-" + std::to_string(s.row + 1);
}
sdv::Point circle_at(Spot s) {
  return {50.0 + 100.0 * s.col, 50.0 + 100.0 * s.row};
}

// The mat, the two twisters' hands and feet, and the chance of falling.
class Game {
 public:
  Game() : engine_(kSeed) {}

  void reset() {
    // Red stands at the bottom (rows 3-4), blue at the top (rows 1-2), facing each other.
    body_[kRed] = {Spot{1, 2}, Spot{2, 2}, Spot{1, 3}, Spot{2, 3}};
    body_[kBlue] = {Spot{2, 1}, Spot{1, 1}, Spot{2, 0}, Spot{1, 0}};
    placed_ = {false, false};
  }
  int spin() { return static_cast<int>(engine_() % 4); }

  /// How far apart the twister's hands and feet are, in circle spacings, were `limb` on `spot`.
  double stretch(Player p, int limb, Spot spot) const {
    auto body = body_[p];
    body[limb] = spot;
    double widest = 0.0;
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        widest = std::max(widest, std::hypot(body[i].col - body[j].col, body[i].row - body[j].row));
      }
    }
    return widest;
  }
  /// How far apart the twister's hands and feet are now.
  double stretch(Player p) const { return stretch(p, 0, body_[p][0]); }
  /// The chance of falling after the `moves`-th move of a round, at a stretch: negligible while
  /// hands and feet stay within about three circles of each other, rising towards a fifth at the
  /// mat's full diagonal, plus a little fatigue per move held, so that a round lasts several
  /// voting periods (seed 000: "typically, each round continues for 10-20 voting periods").
  static double fall_chance(double stretch, int moves) {
    return kMaxFallChance / (1.0 + std::exp(-(stretch - kFallMidpoint) / kFallWidth)) +
           kFatiguePerMove * moves;
  }

  /// What a team's leaders see: the circle that strains the other twister most and its own least.
  Spot best_for(Player team, int limb) const {
    const Player other = team == kRed ? kBlue : kRed;
    Spot best;
    double best_value = -1e9;
    for (int col = 0; col < 4; ++col) {
      for (int row = 0; row < 4; ++row) {
        const Spot s{col, row};
        const double value =
            fall_chance(stretch(other, limb, s), 0) - fall_chance(stretch(team, limb, s), 0);
        if (value > best_value + 1e-12) {
          best_value = value;
          best = s;
        }
      }
    }
    return best;
  }

  void place(Player p, std::int64_t move, int limb, Spot s) {
    body_[p][limb] = s;
    placed_[p] = true;
    applied_[p][move] = circle_name(s);
  }
  /// The circle each move put a limb of twister `p` on, by move number.
  const std::map<std::int64_t, std::string>& applied(Player p) const { return applied_[p]; }
  bool both_placed() const { return placed_[kRed] && placed_[kBlue]; }
  void next_turn() { placed_ = {false, false}; }

  /// After the `moves`-th move of a round: who fell (each twister draws once, red first).
  std::array<bool, 2> falls(int moves) {
    std::array<bool, 2> fell{};
    for (Player p : {kRed, kBlue}) {
      const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
      fell[p] = u < fall_chance(stretch(p), moves);
    }
    return fell;
  }

 private:
  std::mt19937_64 engine_;
  std::array<std::array<Spot, 4>, 2> body_{};
  std::array<bool, 2> placed_{};
  std::array<std::map<std::int64_t, std::string>, 2> applied_;
};

std::optional<Spot> parse_circle(const std::string& name) {
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      if (circle_name({col, row}) == name) {
        return Spot{col, row};
      }
    }
  }
  return std::nullopt;
}

const Value* binding_value(const RoleInfo& role, std::string_view name) {
  for (const Field& f : role.binding) {
    if (f.name == name) {
      return &f.value;
    }
  }
  return nullptr;
}

int limb_of(const RoleInfo& role) {
  const Value* v = binding_value(role, "limb");
  for (int i = 0; v && i < 4; ++i) {
    if (std::get<std::string>(*v) == kLimbs[i]) {
      return i;
    }
  }
  return 0;
}

// A twister: takes its Place role, puts the limb on the circle, says so.
class TwisterRap final : public RapAdapter {
 public:
  TwisterRap(Player player, Game& game) : player_(player), game_(game) {}
  void attach(RapContext& context) override { context_ = &context; }
  void offer(OfferId offer, const RoleInfo&) override { context_->answer(offer, true); }
  void assigned(const RoleInfo& role) override {
    const Value* circle = binding_value(role, "circle");
    const Value* move = binding_value(role, "move");
    const std::optional<Spot> spot =
        circle ? parse_circle(std::get<std::string>(*circle)) : std::nullopt;
    if (!spot || !move || !std::holds_alternative<std::int64_t>(*move)) {
      context_->give_up(role.role, "not a move on the mat");
      return;
    }
    game_.place(player_, std::get<std::int64_t>(*move), limb_of(role), *spot);
    Belief stance("Stance", std::string(kPlayerName[player_]) + "-" + to_text(*move));
    for (const Field& f : role.binding) {
      stance.set(f.name, f.value);
    }
    stance.set(std::string(kPlayerName[player_]) + "_placed", true);
    context_->observe(std::move(stance));
    context_->done(role.role);
  }
  void revoked(const RoleInfo&, RevokeReason) override {}

 private:
  Player player_;
  Game& game_;
  RapContext* context_ = nullptr;
};

struct Decisions final : sdv_adapter::CrowdListener {
  void period_closed(CrowdRap&, const Decision& d) override { all.push_back(d); }
  std::vector<Decision> all;
};

bool load(const std::filesystem::path& dir, std::shared_ptr<const top::PlanLibrary>& plans_out,
          std::shared_ptr<const top::Roster>& roster_out) {
  auto plans = top::load_plans({dir / "tele-twister.xml"});
  auto roster = top::load_roster(dir / "tele-twister-roster.xml");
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
  plans_out = std::make_shared<const top::PlanLibrary>(std::move(plans.get()));
  roster_out = std::make_shared<const top::Roster>(std::move(roster.get()));
  return ok;
}

double team_average(const CrowdRap& crowd, const sdv_adapter::SimulatedCrowd& voters) {
  double sum = 0.0;
  for (const auto& v : voters.voters()) {
    sum += crowd.leadership().score(v.id).low_pass;
  }
  return voters.voters().empty() ? 0.0 : sum / static_cast<double>(voters.voters().size());
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = TELE_ACTOR_DIR;
  const std::filesystem::path out_dir = argc > 1 ? argv[1] : ".";
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  std::shared_ptr<const top::PlanLibrary> plans;
  std::shared_ptr<const top::Roster> roster;
  if (!load(dir, plans, roster)) {
    return 1;
  }
  const std::filesystem::path store_file = out_dir / "tele-twister.sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(store_file.string() + suffix, ec);
  }
  auto store = std::make_shared<sdv::SdvStore>(store_file);

  Game game;
  std::array<Decisions, 2> decisions;
  std::array<std::unique_ptr<sdv_adapter::SimulatedCrowd>, 2> voters;  // outlive the team
  std::array<CrowdRap*, 2> crowds{};
  // The adapters this program knows: the sdv component's crowd (its manifest, our maker) and
  // the twisters.
  proxy::AdapterRegistry adapters;
  sdv_adapter::register_adapters(adapters);
  adapters.replace_maker(
      sdv_adapter::kCrowdAdapter,
      [&](const top::RapSpec& spec,
          const std::shared_ptr<const top::Roster>&) -> std::unique_ptr<RapAdapter> {
        sdv_adapter::CrowdRapOptions options = sdv_adapter::crowd_rap_options(spec);
        options.store = store;  // both teams in one file, each under its own crowd name
        auto rap = std::make_unique<CrowdRap>(std::move(options));
        crowds[spec.id == "red-team" ? kRed : kBlue] = rap.get();
        return rap;
      });
  adapters.add({.name = "twister", .doc = "a player on the mat", .parameters = {}},
               [&](const top::RapSpec& spec, const std::shared_ptr<const top::Roster>&) {
                 return std::make_unique<TwisterRap>(spec.id == "red-twister" ? kRed : kBlue, game);
               });
  proxy::SimulatedTeam team(plans, roster, adapters.factory(roster));
  for (Player p : {kRed, kBlue}) {
    sdv_adapter::SimulatedCrowdOptions o;
    o.seed = kSeed + static_cast<std::uint64_t>(p) + 1;
    o.prefix = std::string(kPlayerName[p]) + "-";
    o.leaders = 2;
    o.followers = 8;
    o.noise = 3;
    o.aim_spread = 0.03;
    // The blue team's leaders are less sure: they often point somewhere else.
    o.leader_accuracy = p == kRed ? 0.9 : 0.7;
    voters[p] = std::make_unique<sdv_adapter::SimulatedCrowd>(
        *crowds[p], o, [&game, p](const sdv_adapter::OpenPeriod& period) {
          return circle_at(game.best_for(p, limb_of(period.role)));
        });
    crowds[p]->listen(decisions[p]);
  }
  team.start();

  std::printf("Tele-Twister: %d rounds of at most %d moves, 30 s voting periods;\n", kRounds,
              kMaxMoves);
  std::printf(
      "13 voters a team (2 leaders, 8 followers, 3 noise); blue's leaders are less sure\n\n");
  std::printf(
      "round  moves  winner  how                                        red score  blue score\n");
  std::array<int, 2> wins{};
  std::int64_t move_no = 0;
  std::string svg;
  bool ok = true;
  for (int round = 1; round <= kRounds; ++round) {
    game.reset();
    std::string how = "nobody fell";
    int winner = -1;
    int moves = 0;
    for (int m = 0; m < kMaxMoves && winner < 0; ++m) {
      const Player chooser = (m + round) % 2 == 1 ? kRed : kBlue;  // teams alternate
      const int limb = game.spin();
      ++move_no;
      game.next_turn();
      team.sense("referee", Belief("Turn", "turn-" + std::to_string(move_no))
                                .set("move", move_no)
                                .set("limb", kLimbs[limb])
                                .set("team", kPlayerName[chooser]));
      ok = ok && team.run_until_idle(5'000'000);
      if (!game.both_placed()) {
        std::fprintf(stderr, "move %lld was not applied\n", static_cast<long long>(move_no));
        return 1;
      }
      ++moves;
      const auto fell = game.falls(moves);
      if (fell[kRed] != fell[kBlue]) {
        winner = fell[kRed] ? kBlue : kRed;
        how = std::string(kPlayerName[fell[kRed] ? kRed : kBlue]) + " twister fell (" +
              kPlayerName[chooser] + "'s move, " + kLimbs[limb] + ")";
      } else if (fell[kRed]) {
        how = "both fell: a draw";
        break;
      }
    }
    if (winner >= 0) {
      ++wins[winner];
    }
    std::printf("%5d  %5d  %-6s  %-41s  %9.3f  %10.3f\n", round, moves,
                winner < 0 ? "-" : kPlayerName[winner], how.c_str(),
                team_average(*crowds[kRed], *voters[kRed]),
                team_average(*crowds[kBlue], *voters[kBlue]));
    if (round == 1 && !decisions[kRed].all.empty()) {
      const Decision& d = decisions[kRed].all.back();
      svg =
          sdv_adapter::render_decision_svg(d, crowds[kRed]->options().analysis.session,
                                           crowds[kRed]->options().decisions[0].candidates(d.role));
    }
  }

  std::printf("\nwins: red %d, blue %d\n", wins[kRed], wins[kBlue]);
  for (Player p : {kRed, kBlue}) {
    const auto ranking = crowds[p]->leadership().ranking();
    std::size_t decided = 0;
    for (const Decision& d : decisions[p].all) {
      decided += d.decided();
    }
    std::printf("\n%s team: %zu moves chosen in %zu voting periods; best voters:\n", kPlayerName[p],
                decided, decisions[p].all.size());
    for (std::size_t i = 0; i < 4 && i < ranking.size(); ++i) {
      std::printf("  %-16s %-8s low-pass %.3f  moving-avg %.3f\n", ranking[i].first.c_str(),
                  std::string(sdv_adapter::to_string(voters[p]->kind_of(ranking[i].first))).c_str(),
                  ranking[i].second.low_pass, ranking[i].second.moving_average);
    }
    ok = ok && decided == decisions[p].all.size() && !ranking.empty() &&
         voters[p]->kind_of(ranking[0].first) == sdv_adapter::VoterKind::leader;
  }
  // Every move applied is the majority move of the team whose turn it was, on both twisters.
  std::size_t checked = 0;
  for (Player p : {kRed, kBlue}) {
    for (const Decision& d : decisions[p].all) {
      const Value* move = binding_value(d.role, "move");
      const std::int64_t n = move ? std::get<std::int64_t>(*move) : 0;
      for (Player twister : {kRed, kBlue}) {
        const auto it = game.applied(twister).find(n);
        ok = ok && d.choice && it != game.applied(twister).end() && it->second == d.choice->name;
      }
      ++checked;
    }
  }
  ok = ok && checked == static_cast<std::size_t>(move_no);
  const std::filesystem::path svg_file = out_dir / "tele-twister.svg";
  std::ofstream(svg_file) << svg;
  std::printf("\nwrote %s (red's last move of round 1) and %s\n", svg_file.c_str(),
              store_file.c_str());
  for (Player p : {kRed, kBlue}) {
    crowds[p]->unlisten(decisions[p]);
  }
  if (!ok || svg.empty()) {
    std::fprintf(stderr, "tele-twister: the run did not go as it should (see above)\n");
    return 1;
  }
  return 0;
}
