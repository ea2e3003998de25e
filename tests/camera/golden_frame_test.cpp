// Nothing lost (issue 16): the frame and satisfaction of a set of searches, pinned to the output
// of the code before the issue-16 speed work, bit for bit (%.17g). Section V workloads of several
// sizes, both algorithms, both sound pruning rules, one and two threads, and a hint.
// The expected values were printed by RAPTEAM_FRAME_PRINT_GOLDEN=1 with the old code.
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <rapteam/camera/frame_selection.hpp>
#include <rapteam/camera/workload.hpp>

namespace {

using namespace rapteam::camera;

struct Case {
  const char* name;
  std::size_t n;
  double eps;
  bool lattice;    // Algorithm 1 rather than 2
  bool contained;  // Pruning::contained_frames rather than containment_bounds
  unsigned threads;
  bool hint;  // the centre of the panorama at zmax as the hint
};

struct Golden {
  Case c;
  const char* answer;  // "x y z s", each %.17g
};

// clang-format off
const Golden kGolden[] = {
#include "golden_frame.inc"
};
// clang-format on

std::string answer_of(const Case& c, std::uint64_t seed, bool coarse_start = true) {
  const Camera camera{500, 500, 40, 80, 4, 3};
  std::mt19937_64 random(1000 + seed);
  const Problem problem{camera, seed_workload(camera, c.n, random)};
  SearchOptions options;
  options.epsilon = c.eps;
  options.algorithm = c.lattice ? Algorithm::exhaustive_lattice : Algorithm::branch_and_bound;
  options.pruning = c.contained ? Pruning::contained_frames : Pruning::containment_bounds;
  options.threads = c.threads;
  options.coarse_start = coarse_start;
  if (c.hint) {
    options.hint = Frame{250, 250, 80};
  }
  const SearchResult r = select_frame(problem, options);
  char text[160];
  std::snprintf(text, sizeof text, "%.17g %.17g %.17g %.17g", r.frame.x, r.frame.y, r.frame.z,
                r.satisfaction);
  return text;
}

TEST(FrameGolden, FramesAndSatisfactionEqualThoseOfTheCodeBeforeIssue16) {
  const bool print = std::getenv("RAPTEAM_FRAME_PRINT_GOLDEN") != nullptr;
  for (const Golden& g : kGolden) {
    const Case& c = g.c;
    const std::string answer = answer_of(c, c.n % 5);
    if (print) {
      std::printf("    {{\"%s\", %zu, %g, %s, %s, %u, %s}, \"%s\"},\n", c.name, c.n, c.eps,
                  c.lattice ? "true" : "false", c.contained ? "true" : "false", c.threads,
                  c.hint ? "true" : "false", answer.c_str());
      continue;
    }
    EXPECT_EQ(answer, g.answer) << c.name;
  }
}

}  // namespace

namespace {

// SearchOptions::coarse_start only changes where Algorithm 2's pruning starts from (the value of a
// frame of the lattice): the answer is the same lattice optimum, bit for bit, with it and without
// it, on every case above where it applies (epsilon 0.05 and 0.02, one and two threads).
TEST(FrameGolden, TheCoarseStartReturnsTheFrameOfTheSearchWithoutIt) {
  int compared = 0;
  for (const Golden& g : kGolden) {
    const Case& c = g.c;
    if (c.lattice || c.contained || c.eps > 0.125) {
      continue;  // no coarse start there
    }
    EXPECT_EQ(answer_of(c, c.n % 5, true), answer_of(c, c.n % 5, false)) << c.name;
    EXPECT_EQ(answer_of(c, c.n % 5, false), g.answer) << c.name;
    ++compared;
  }
  EXPECT_GE(compared, 5);
}

// Where SearchOptions::coarse_start applies (docs/frame-selection.md): Algorithm 2 with the
// containment bounds on a lattice of 2^17 frames or more with 4 epsilon <= 0.5; nowhere else, and
// never when switched off.
TEST(FrameGolden, ACoarseStartIsTakenOnlyOnLargeLatticesOfAlgorithmTwo) {
  const Camera camera{500, 500, 40, 80, 4, 3};
  std::mt19937_64 random(7);
  const Problem problem{camera, seed_workload(camera, 40, random)};
  auto coarse = [&](double eps, Algorithm algorithm, Pruning pruning, bool on) {
    SearchOptions o;
    o.epsilon = eps;
    o.algorithm = algorithm;
    o.pruning = pruning;
    o.coarse_start = on;
    o.threads = 1;
    return select_frame(problem, o).coarse_evaluated;
  };
  const auto bnb = Algorithm::branch_and_bound;
  EXPECT_GT(coarse(0.05, bnb, Pruning::containment_bounds, true), 0U);
  EXPECT_EQ(coarse(0.05, bnb, Pruning::containment_bounds, false), 0U);
  EXPECT_EQ(coarse(0.05, bnb, Pruning::contained_frames, true), 0U);
  EXPECT_EQ(coarse(0.05, Algorithm::exhaustive_lattice, Pruning::containment_bounds, true), 0U);
  EXPECT_EQ(coarse(0.2, bnb, Pruning::containment_bounds, true), 0U);  // 15 thousand frames
}

}  // namespace
