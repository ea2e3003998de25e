// sharecam - one pan-tilt-zoom camera shared by many online users, motion sensors and the team
// (seed 002): the camera director picks, every second, the frame that satisfies the requests best.
//
// What it teaches:
//   - The frame-selection coordination role is filled by a camera director RAP
//     (Adapter="camera.director", rapteam::camera_adapter::CameraDirector) that commands a camera
//     RAP (Adapter="camera.ptz", a simulated camera with a one-second servo time). Both are
//     configured by their roster entries (sharecam-roster.xml); CameraAdapters links them.
//   - Requests come from three kinds of source: people and motion sensors hand theirs to the
//     director (submit/cancel, as a web front end would), and the team's own beliefs become
//     requests through a plan: the supervisor reports a Hazard, "Watch Hazard" (sharecam.xml)
//     gives the director a role bound to its x and y, and the role is a request until the hazard
//     is cleared.
//   - The traffic of the seed's field tests (section V-B): "only 5% of requests occupy 95% of
//     system time and 95% of users compete for the remaining 5% of the time". Read here as: 95%
//     of the requests arrive in bursts that take 5% of the periods (people crowding in to watch a
//     crane lift), the rest trickle in during the quiet 95% (camera::burst_workload).
//   - Every request and every period's frame go to SQLite; the busiest period is drawn as SVG.
//
// Run: rapteam_example_sharecam [OUTPUT_DIR] [PERIODS]. Deterministic in everything but the search
// times it prints; PERIODS (default 120) one-second periods take a few seconds. It prints one line
// per period and a summary, writes OUTPUT_DIR/sharecam.sqlite and OUTPUT_DIR/sharecam.svg, and
// ends with "sharecam: PASS" (exit status 0) when the run looks as it should, else exit status 1.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <rapteam/camera/frame_store.hpp>
#include <rapteam/camera/svg.hpp>
#include <rapteam/camera/workload.hpp>
#include <rapteam/camera_adapter/roster_options.hpp>
#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/top/loader.hpp>

namespace {

using namespace rapteam;
using camera::RequestSource;
using camera_adapter::CameraDirector;
using camera_adapter::PeriodReport;

constexpr std::uint64_t kSeed = 2008;  // the year of seed 002's field tests
constexpr std::size_t kPeople = 200;   // online users, each asks now and then
constexpr std::size_t kSensors = 24;   // motion detectors around the site

// Prints one line per period and keeps what the summary and the picture need.
class Console final : public camera_adapter::DirectorListener {
 public:
  explicit Console(const camera::Timeline& timeline) : timeline_(timeline) {}

  void period_done(CameraDirector& director, const PeriodReport& r) override {
    std::size_t people = 0, sensors = 0, team = 0, served = 0;
    for (std::size_t i = 0; i < r.requests.size(); ++i) {
      const RequestSource s = r.requests[i].source;
      people += s == RequestSource::person;
      sensors += s == RequestSource::motion_sensor;
      team += s == RequestSource::team_belief;
      served += r.request_satisfaction[i] > 0;
      if (s == RequestSource::team_belief && r.request_satisfaction[i] > 0) {
        ++hazard_in_view_;
      }
    }
    const bool burst = r.period - 1 < timeline_.in_burst.size() && timeline_.in_burst[r.period - 1];
    const double n = static_cast<double>(r.requests.size());
    const double mean = n > 0 ? r.result.satisfaction / n : 0;
    const double ms = to_seconds(r.elapsed) * 1e3;
    std::printf("%6llu  %-5s %6zu %7zu %4zu   [%5.1f %5.1f %4.1f]  %8.2f  %5.3f  %6zu  %7.2f\n",
                static_cast<unsigned long long>(r.period), burst ? "burst" : "", people, sensors,
                team, r.result.frame.x, r.result.frame.y, r.result.frame.z, r.result.satisfaction,
                mean, served, ms);
    (burst ? burst_ : quiet_).add(mean, ms, n);
    max_ms_ = std::max(max_ms_, ms);
    if (r.requests.size() >= busiest_.requests.size()) {
      busiest_ = camera::Problem{director.options().camera, {}};
      for (const auto& a : r.requests) {
        busiest_.requests.push_back(a.request);
      }
      busiest_frame_ = r.result.frame;
      busiest_period_ = r.period;
    }
    ++periods_;
  }

  struct Tally {
    double mean_sum = 0, ms_sum = 0, requests = 0;
    std::size_t periods = 0;
    void add(double mean, double ms, double n) {
      mean_sum += mean;
      ms_sum += ms;
      requests += n;
      ++periods;
    }
    double per(double v) const { return periods ? v / static_cast<double>(periods) : 0; }
  };

  const camera::Timeline& timeline_;
  Tally burst_, quiet_;
  double max_ms_ = 0;
  std::size_t hazard_in_view_ = 0;
  std::size_t periods_ = 0;
  camera::Problem busiest_;
  camera::Frame busiest_frame_;
  std::uint64_t busiest_period_ = 0;
};

int run(const std::filesystem::path& out, std::size_t periods) {
  std::filesystem::create_directories(out);
  const auto db = out / "sharecam.sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(db.string() + suffix);
  }
  const std::filesystem::path dir = SHARECAM_DIR;
  auto roster =
      std::make_shared<const top::Roster>(top::load_roster(dir / "sharecam-roster.xml").get());
  auto plans =
      std::make_shared<const top::PlanLibrary>(top::load_plans({dir / "sharecam.xml"}).get());

  auto store = std::make_shared<camera::FrameStore>(db.string());
  // The search time shown per period: the example may read a clock, the library may not.
  const auto start = std::chrono::steady_clock::now();
  auto made = std::make_shared<camera_adapter::CameraAdapters>(
      roster, camera_adapter::DirectorDefaults{store, [start] {
                                                 return std::chrono::duration_cast<Duration>(
                                                     std::chrono::steady_clock::now() - start);
                                               }});
  camera_adapter::CameraAdapters& adapters = *made;
  // The camera component registers both adapters, made through `made` so that we can reach them.
  proxy::AdapterRegistry registry;
  camera_adapter::register_adapters(registry, made);
  proxy::SimulatedTeam team(plans, roster, registry.factory(roster));
  team.start();
  CameraDirector& director = *adapters.director("director");
  const camera::Camera cam = director.options().camera;

  std::mt19937_64 random(kSeed);
  camera::BurstWorkloadOptions load;
  load.periods = periods;
  load.requests = 5 * periods;
  load.mean_burst_length = 3;
  const camera::Timeline timeline = camera::burst_workload(cam, load, random);

  // Period k (1, 2, ...) runs at k s; a request of the timeline's period p (0-based) arrives half
  // a second before period p + 1 and leaves half a second before its departure's.
  auto& executor = team.executor();
  auto ids = std::make_shared<std::map<std::uint64_t, camera_adapter::RequestId>>();
  for (const camera::TimedRequest& r : timeline.requests) {
    const std::string who = r.source == RequestSource::person
                                ? "user-" + std::to_string(r.id % kPeople)
                                : "pir-" + std::to_string(r.id % kSensors);
    executor.schedule_at(TimePoint(seconds(static_cast<double>(r.arrival) + 0.5)),
                         [&director, ids, r, who] {
                           (*ids)[r.id] = director.submit({r.source, who, r.request, std::nullopt});
                         });
    executor.schedule_at(TimePoint(seconds(static_cast<double>(r.departure) + 0.5)),
                         [&director, ids, id = r.id] { director.cancel(ids->at(id)); });
  }
  // The supervisor sees a crane swinging a load at (320, 140) for the middle third of the run.
  const auto hazard = [](bool cleared) {
    return Belief("Hazard", "crane-load")
        .set("name", "crane-load")
        .set("x", 320.0)
        .set("y", 140.0)
        .set("cleared", cleared);
  };
  const double third = static_cast<double>(periods) / 3;
  executor.schedule_at(TimePoint(seconds(third + 0.25)),
                       [&team, hazard] { team.sense("supervisor", hazard(false)); });
  executor.schedule_at(TimePoint(seconds(2 * third + 0.25)),
                       [&team, hazard] { team.sense("supervisor", hazard(true)); });

  Console console(timeline);
  director.listen(console);
  std::printf(
      "sharecam: %zu periods of 1 s, %zu requests (%zu users, %zu motion sensors, and the "
      "team's hazards), camera %gx%g z in [%g, %g], eps %g\n",
      periods, timeline.requests.size(), kPeople, kSensors, cam.w, cam.h, cam.zmin, cam.zmax,
      director.options().search.epsilon);
  std::printf(
      "period        people sensors team   frame [x y z]         s(c)  mean s  served  "
      "search ms\n");
  team.run_for(seconds(static_cast<double>(periods) + 0.5));
  director.unlisten(console);

  std::ofstream(out / "sharecam.svg")
      << camera::render_svg(console.busiest_, console.busiest_frame_);
  const auto frames = store->frames(director.session());
  const auto requests = store->requests(director.session());
  const std::size_t from_team =
      static_cast<std::size_t>(std::count_if(requests.begin(), requests.end(), [](const auto& r) {
        return r.source == RequestSource::team_belief;
      }));
  std::printf(
      "\nbursts: %zu periods, %.0f requests per period, mean satisfaction per request "
      "%.3f, search %.2f ms\n",
      console.burst_.periods, console.burst_.per(console.burst_.requests),
      console.burst_.per(console.burst_.mean_sum), console.burst_.per(console.burst_.ms_sum));
  std::printf(
      "quiet:  %zu periods, %.0f requests per period, mean satisfaction per request "
      "%.3f, search %.2f ms\n",
      console.quiet_.periods, console.quiet_.per(console.quiet_.requests),
      console.quiet_.per(console.quiet_.mean_sum), console.quiet_.per(console.quiet_.ms_sum));
  std::printf("slowest search %.2f ms (the camera's servo time is 1 s)\n", console.max_ms_);
  std::printf("hazard in view in %zu periods; camera at [%.1f %.1f %.1f] after %llu moves\n",
              console.hazard_in_view_, adapters.camera("cam")->frame().x,
              adapters.camera("cam")->frame().y, adapters.camera("cam")->frame().z,
              static_cast<unsigned long long>(adapters.camera("cam")->moves()));
  std::printf(
      "stored in %s: %zu requests (%zu from the team), %zu frames; %s: period %llu, "
      "%zu requests\n",
      db.string().c_str(), requests.size(), from_team, frames.size(),
      (out / "sharecam.svg").string().c_str(),
      static_cast<unsigned long long>(console.busiest_period_), console.busiest_.requests.size());

  bool ok = true;
  auto check = [&ok](bool condition, const char* what) {
    if (!condition) {
      std::printf("sharecam: FAIL: %s\n", what);
      ok = false;
    }
  };
  check(console.periods_ == periods && frames.size() == periods, "one frame per period, stored");
  check(requests.size() == timeline.requests.size() + 1, "every request stored, and the hazard's");
  check(from_team == 1 && console.hazard_in_view_ > 0, "the hazard became a request, in view");
  check(console.burst_.periods > 0 && console.burst_.per(console.burst_.requests) >
                                          5 * console.quiet_.per(console.quiet_.requests),
        "bursts much busier than quiet time");
  if (ok) {
    std::printf("sharecam: PASS\n");
  }
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::filesystem::path out = argc > 1 ? argv[1] : "sharecam-out";
    std::size_t periods = 120;
    if (argc > 2) {
      const long n = std::strtol(argv[2], nullptr, 10);
      if (n < 10 || n > 100000) {
        std::fprintf(stderr, "sharecam: PERIODS must be a number from 10 to 100000\n");
        return 2;
      }
      periods = static_cast<std::size_t>(n);
    }
    return run(out, periods);
  } catch (const rapteam::LoadError& e) {
    for (const auto& d : e.diagnostics()) {
      std::fprintf(stderr, "%s\n", d.str().c_str());
    }
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sharecam: %s\n", e.what());
    return 1;
  }
}
