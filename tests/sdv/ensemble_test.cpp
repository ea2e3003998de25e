// The ensemble interest function: voter interest functions are truncated normals with unit volume
// over the image, discretised as cell masses; incremental updates agree with a full recomputation.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/sdv/ensemble.hpp>

namespace {

using rapteam::sdv::Covariance;
using rapteam::sdv::Ensemble;
using rapteam::sdv::ImageGrid;
using rapteam::sdv::KernelOptions;
using rapteam::sdv::Placement;
using rapteam::sdv::Point;

double phi(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

// The voter interest function of docs/sdv.md computed directly, without the kernel machinery:
// N(mean, sigma^2 I) with its mean at the centre of the votel's cell, integrated exactly over
// each cell and divided by its exact integral over the image.
std::vector<double> expected_cell_masses(const ImageGrid& g, Point votel, double sigma) {
  const double mx = (g.col_of(votel.x) + 0.5) * g.cell_width();
  const double my = (g.row_of(votel.y) + 0.5) * g.cell_height();
  const double zx = phi((g.width - mx) / sigma) - phi(-mx / sigma);
  const double zy = phi((g.height - my) / sigma) - phi(-my / sigma);
  std::vector<double> out(static_cast<std::size_t>(g.cells()));
  for (int row = 0; row < g.rows; ++row) {
    const double py =
        phi(((row + 1) * g.cell_height() - my) / sigma) - phi((row * g.cell_height() - my) / sigma);
    for (int col = 0; col < g.cols; ++col) {
      const double px =
          phi(((col + 1) * g.cell_width() - mx) / sigma) - phi((col * g.cell_width() - mx) / sigma);
      out[static_cast<std::size_t>(row) * g.cols + col] = px * py / (zx * zy);
    }
  }
  return out;
}

double total(std::span<const double> values) {
  return std::accumulate(values.begin(), values.end(), 0.0);
}

TEST(SdvEnsemble, OneVoterInTheMiddleHasUnitVolume) {
  const ImageGrid grid{.width = 640, .height = 480};
  Ensemble e(grid, Covariance::isotropic(12.0));
  e.add({{320.0, 240.0}});
  EXPECT_EQ(e.votes(), 1u);
  EXPECT_NEAR(total(e.mass()), 1.0, 1e-12);
  double integral = 0.0;  // density times cell area, summed: the unit volume of f_k
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      integral += e.density(col, row) * grid.cell_area();
    }
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);
}

TEST(SdvEnsemble, CellMassesAreTheTruncatedNormalIntegrals) {
  // A wide support makes the kernel's cut-off negligible, so the grid must match the exact
  // truncated integrals, on the edge and in the corner as well as inside.
  const ImageGrid grid{.width = 320, .height = 240, .cols = 80, .rows = 60};
  const double sigma = 9.0;
  for (const Point votel :
       {Point{160, 120}, Point{0, 0}, Point{320, 240}, Point{2, 130}, Point{317.5, 1.0}}) {
    Ensemble e(grid, Covariance::isotropic(sigma), KernelOptions{.support_sigmas = 9.0});
    e.add({votel});
    const std::vector<double> expected = expected_cell_masses(grid, votel, sigma);
    for (std::size_t c = 0; c < expected.size(); ++c) {
      ASSERT_NEAR(e.mass()[c], expected[c], 1e-13)
          << "votel (" << votel.x << ", " << votel.y << "), cell " << c;
    }
  }
}

TEST(SdvEnsemble, VotesOnTheEdgeKeepUnitVolume) {
  const ImageGrid grid{.width = 640, .height = 480};
  for (const Point votel :
       {Point{0, 0}, Point{640, 480}, Point{320, 0}, Point{0, 240}, Point{640, 17}}) {
    Ensemble e(grid, Covariance::isotropic(40.0));
    e.add({votel});
    EXPECT_NEAR(total(e.mass()), 1.0, 1e-12) << votel.x << ", " << votel.y;
  }
  // Truncation concentrates the mass that remains on the image: a corner votel's peak is close to
  // four times an interior one's (exactly 1 / (Zx * Zy) with Z ~ 0.5 a little more than a half).
  Ensemble inside(grid, Covariance::isotropic(40.0));
  inside.add({{322.0, 242.0}});
  Ensemble corner(grid, Covariance::isotropic(40.0));
  corner.add({{0.0, 0.0}});
  const double ratio =
      corner.mass()[0] / inside.mass()[static_cast<std::size_t>(grid.cell_of({322, 242}))];
  // The corner votel's mean is the centre of cell (0, 0): 2 units from the left edge (cells are
  // 4 wide) and 1.5 from the top (3 high); almost nothing is lost at the far edges.
  const double zx = phi((640.0 - 2.0) / 40.0) - phi(-2.0 / 40.0);
  const double zy = phi((480.0 - 1.5) / 40.0) - phi(-1.5 / 40.0);
  EXPECT_NEAR(ratio, 1.0 / (zx * zy), 1e-3);
}

TEST(SdvEnsemble, SubcellPositionsApproachTheExactMean) {
  // With 16 sub-cells the mean sits within 1/32 cell of the votel: the masses are close to those
  // of a normal centred exactly on the votel.
  const ImageGrid grid{.width = 100, .height = 100, .cols = 50, .rows = 50, .subcell = 16};
  const double sigma = 3.0;
  const Point votel{41.3, 57.9};
  Ensemble e(grid, Covariance::isotropic(sigma), KernelOptions{.support_sigmas = 9.0});
  e.add({votel});
  double worst = 0.0;
  const double peak = *std::max_element(e.mass().begin(), e.mass().end());
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const double px =
          phi(((col + 1) * 2.0 - votel.x) / sigma) - phi((col * 2.0 - votel.x) / sigma);
      const double py =
          phi(((row + 1) * 2.0 - votel.y) / sigma) - phi((row * 2.0 - votel.y) / sigma);
      worst = std::max(worst, std::abs(e.mass()[row * 50 + col] - px * py));
    }
  }
  EXPECT_LT(worst, 0.02 * peak);
}

TEST(SdvEnsemble, CorrelatedInterestFunctionMatchesBruteForceIntegration) {
  const ImageGrid grid{.width = 60, .height = 60, .cols = 30, .rows = 30};
  const Covariance cov{16.0, 9.6, 9.0};  // sd 4 and 3, correlation 0.8
  Ensemble e(grid, Covariance::isotropic(1.0), KernelOptions{.support_sigmas = 7.0});
  const auto k = e.kernel(cov);
  const Point votel{29.0, 31.0};  // cell (14, 15), centre (29, 31)
  e.add({votel, k});
  // Midpoint rule on a 40 x 40 sub-grid of every cell, then normalised over the image.
  const double det = cov.xx * cov.yy - cov.xy * cov.xy;
  std::vector<double> brute(static_cast<std::size_t>(grid.cells()));
  for (int row = 0; row < 30; ++row) {
    for (int col = 0; col < 30; ++col) {
      double sum = 0.0;
      for (int i = 0; i < 40; ++i) {
        for (int j = 0; j < 40; ++j) {
          const double dx = col * 2.0 + (i + 0.5) / 20.0 - votel.x;
          const double dy = row * 2.0 + (j + 0.5) / 20.0 - votel.y;
          sum +=
              std::exp(-0.5 * (cov.yy * dx * dx - 2 * cov.xy * dx * dy + cov.xx * dy * dy) / det);
        }
      }
      brute[row * 30 + col] = sum;
    }
  }
  const double z = total(brute);
  EXPECT_NEAR(total(e.mass()), 1.0, 1e-12);
  for (std::size_t c = 0; c < brute.size(); ++c) {
    ASSERT_NEAR(e.mass()[c], brute[c] / z, 2e-5) << "cell " << c;
  }
  // The correlation shows: the cell up-left of the mean's carries much more than up-right's.
  EXPECT_GT(e.mass()[14 * 30 + 13], 3 * e.mass()[14 * 30 + 15]);
}

TEST(SdvEnsemble, IncrementalUpdatesAgreeWithFullRecomputation) {
  const ImageGrid grid{.width = 640, .height = 480, .subcell = 2};
  Ensemble live(grid, Covariance::isotropic(10.0));
  Ensemble full(grid, Covariance::isotropic(10.0));
  const Covariance shapes[] = {Covariance::isotropic(10.0), Covariance{400.0, 0.0, 100.0},
                               Covariance{150.0, -90.0, 120.0}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.0, 640.0);
  std::uniform_real_distribution<double> y(0.0, 480.0);
  std::vector<Placement> current;
  std::vector<Covariance> shape_of;
  for (int step = 0; step < 3000; ++step) {
    const int what = static_cast<int>(rng() % 10);
    if (current.empty() || what < 5) {  // a new voter
      const Covariance& c = shapes[rng() % 3];
      current.push_back({{x(rng), y(rng)}, live.kernel(c)});
      shape_of.push_back(c);
      live.add(current.back());
    } else if (what < 9) {  // a voter moves
      const std::size_t i = rng() % current.size();
      const Placement to{{x(rng), y(rng)}, current[i].kernel};
      live.move(current[i], to);
      current[i] = to;
    } else {  // a voter leaves
      const std::size_t i = rng() % current.size();
      live.remove(current[i]);
      current.erase(current.begin() + static_cast<std::ptrdiff_t>(i));
      shape_of.erase(shape_of.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
  std::vector<Placement> again;
  for (std::size_t i = 0; i < current.size(); ++i) {
    again.push_back({current[i].at, full.kernel(shape_of[i])});
  }
  full.assign(again);
  ASSERT_EQ(live.votes(), full.votes());
  for (std::size_t c = 0; c < live.mass().size(); ++c) {
    ASSERT_NEAR(live.mass()[c], full.mass()[c], 1e-10) << "cell " << c;
    ASSERT_EQ(live.counts()[c], full.counts()[c]) << "cell " << c;
  }
}

TEST(SdvEnsemble, BinnedConvolutionEqualsOneInterestFunctionPerVotel) {
  // Many votels take the binned, convolved path of assign(); adding them one by one takes the
  // per-votel path. Same sum.
  const ImageGrid grid{.width = 300, .height = 200, .cols = 120, .rows = 80};
  std::mt19937 rng(11);
  std::normal_distribution<double> around(0.0, 30.0);
  std::vector<Placement> votels;
  for (int i = 0; i < 50000; ++i) {
    votels.push_back({{std::clamp(150.0 + around(rng), 0.0, 300.0),
                       std::clamp(100.0 + around(rng), 0.0, 200.0)}});
  }
  Ensemble batch(grid, Covariance::isotropic(6.0));
  batch.assign(votels);
  Ensemble one_by_one(grid, Covariance::isotropic(6.0));
  for (const Placement& p : votels) {
    one_by_one.add(p);
  }
  EXPECT_NEAR(total(batch.mass()), 50000.0, 1e-7);
  for (std::size_t c = 0; c < batch.mass().size(); ++c) {
    ASSERT_NEAR(batch.mass()[c], one_by_one.mass()[c], 1e-9) << "cell " << c;
  }
}

TEST(SdvEnsemble, RemovingEveryVotelLeavesExactZeros) {
  Ensemble e(ImageGrid{.width = 10, .height = 10, .cols = 10, .rows = 10},
             Covariance::isotropic(1));
  e.add({{3, 3}});
  e.add({{7, 2}});
  e.remove({{3, 3}});
  e.remove({{7, 2}});
  EXPECT_EQ(e.votes(), 0u);
  for (const double m : e.mass()) {
    ASSERT_EQ(m, 0.0);
  }
}

// reset() is a new Ensemble in old memory: after a reset to another grid and shape (with a
// reserve() between), a recomputation equals that of a freshly constructed ensemble bit for bit;
// a reset the constructor would refuse throws and leaves the ensemble as it was.
TEST(SdvEnsemble, AResetEnsembleEqualsANewOneAndARefusedResetChangesNothing) {
  const ImageGrid small{.width = 10, .height = 10, .cols = 10, .rows = 10};
  const ImageGrid large{.width = 640, .height = 480, .cols = 97, .rows = 61};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0);
  std::vector<Point> points(3000);
  for (Point& p : points) {
    p = {x(rng), y(rng)};
  }
  Ensemble reused(small, Covariance::isotropic(1));
  reused.add({{3, 3}});
  reused.reserve(100);  // fewer than assigned below: assign() grows what it needs
  reused.reset(large, Covariance::isotropic(12));
  reused.assign(std::span<const Point>(points));
  Ensemble fresh(large, Covariance::isotropic(12));
  fresh.assign(std::span<const Point>(points));
  ASSERT_EQ(reused.votes(), points.size());
  EXPECT_TRUE(std::equal(reused.mass().begin(), reused.mass().end(), fresh.mass().begin(),
                         fresh.mass().end()));
  EXPECT_TRUE(std::equal(reused.counts().begin(), reused.counts().end(), fresh.counts().begin(),
                         fresh.counts().end()));

  EXPECT_THROW(reused.reset(small, Covariance{-1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(reused.reset(ImageGrid{.width = 0, .height = 10}, Covariance::isotropic(1)),
               std::invalid_argument);
  EXPECT_THROW(reused.reset(small, Covariance::isotropic(1), KernelOptions{.support_sigmas = 0}),
               std::invalid_argument);
  EXPECT_EQ(reused.grid().cols, large.cols);
  EXPECT_EQ(reused.votes(), points.size());
  EXPECT_TRUE(std::equal(reused.mass().begin(), reused.mass().end(), fresh.mass().begin(),
                         fresh.mass().end()));
}

TEST(SdvEnsemble, RejectsVotelsOffTheImageAndBadShapes) {
  Ensemble e(ImageGrid{.width = 10, .height = 10, .cols = 10, .rows = 10},
             Covariance::isotropic(1));
  EXPECT_THROW(e.add({{-0.1, 3}}), std::invalid_argument);
  EXPECT_THROW(e.add({{3, 10.5}}), std::invalid_argument);
  EXPECT_THROW(e.add({{std::nan(""), 3}}), std::invalid_argument);
  EXPECT_THROW(e.remove({{3, 3}}), std::invalid_argument);  // never added
  EXPECT_THROW((void)e.kernel(Covariance{-1, 0, 1}), std::invalid_argument);
  EXPECT_THROW((void)e.kernel(Covariance{1, 1, 1}), std::invalid_argument);  // singular
  EXPECT_THROW(Ensemble(ImageGrid{.width = 0, .height = 10}, Covariance::isotropic(1)),
               std::invalid_argument);
  EXPECT_EQ(e.votes(), 0u);
}

}  // namespace

namespace {

TEST(SdvEnsemble, RefusesWorkThatWouldExhaustMemory) {
  using rapteam::sdv::Covariance;
  using rapteam::sdv::Ensemble;
  using rapteam::sdv::ImageGrid;
  // 2048 x 2048 cells with 16 x 16 sub-cells would be a billion bins.
  EXPECT_THROW(
      Ensemble(ImageGrid{.width = 1, .height = 1, .cols = 2048, .rows = 2048, .subcell = 16},
               Covariance::isotropic(0.01)),
      std::invalid_argument);
  // A correlated shape as wide as a 2048 x 2048 grid.
  Ensemble e(ImageGrid{.width = 2048, .height = 2048, .cols = 2048, .rows = 2048},
             Covariance::isotropic(1.0));
  EXPECT_THROW((void)e.kernel(Covariance{1e6, 5e5, 1e6}), std::invalid_argument);
}

// Issue 16, fourth round: positions are binned a block at a time; a position off the image (or
// NaN) anywhere in a block, and in the tail after the last whole block, is still reported by
// its coordinates, and the grid is left empty.
TEST(SdvEnsemble, AssigningPositionsNamesTheFirstOneOffTheImageWhereverItIs) {
  const ImageGrid grid{.width = 640, .height = 480};
  for (const std::size_t bad :
       {std::size_t{0}, std::size_t{63}, std::size_t{64}, std::size_t{129}, std::size_t{198}}) {
    for (const Point off : {Point{640.5, 10.0}, Point{-0.25, 10.0}, Point{10.0, 480.5},
                            Point{10.0, -1.0}, Point{std::nan(""), 10.0}}) {
      std::vector<Point> points(199, Point{320.0, 240.0});
      points[bad] = off;
      if (bad + 1 < points.size()) {
        points[bad + 1] = {700.0, 700.0};  // a later one is not the one named
      }
      Ensemble e(grid, Covariance::isotropic(10.0));
      try {
        e.assign(points);
        ADD_FAILURE() << "no error for index " << bad;
      } catch (const std::invalid_argument& error) {
        const std::string expected =
            "votel (" + std::to_string(off.x) + ", " + std::to_string(off.y) + ")";
        EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
      }
      EXPECT_TRUE(std::all_of(e.counts().begin(), e.counts().end(), [](auto c) { return c == 0; }));
    }
  }
}

// Issue 16: assign() from positions alone is the Placement path with the default kernel, bit for
// bit, and lookup_assigned() finds each votel's cell as CellLocator does; on a grid whose fine
// bins fit 16 bits, on one whose bins need 32, and with sub-cells.
TEST(SdvEnsemble, AssigningPositionsEqualsAssigningPlacementsAndLooksUpEachVotelsCell) {
  for (const ImageGrid grid : {ImageGrid{.width = 640, .height = 480},
                               ImageGrid{.width = 640, .height = 480, .cols = 300, .rows = 300},
                               ImageGrid{.width = 640, .height = 480, .subcell = 3}}) {
    std::mt19937 rng(16);
    std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0);
    std::vector<Point> points(5000);
    std::vector<Placement> placements;
    for (Point& p : points) {
      p = {x(rng), y(rng)};
      placements.push_back({p});
    }
    points.back() = {640.0, 480.0};  // the far corner belongs to the last cell
    placements.back() = {points.back()};
    Ensemble from_points(grid, Covariance::isotropic(10.0));
    Ensemble from_placements(grid, Covariance::isotropic(10.0));
    from_points.assign(points);
    from_placements.assign(placements);
    ASSERT_TRUE(std::equal(from_points.mass().begin(), from_points.mass().end(),
                           from_placements.mass().begin()))
        << grid.cols << " x " << grid.rows << " / " << grid.subcell;
    ASSERT_TRUE(std::equal(from_points.counts().begin(), from_points.counts().end(),
                           from_placements.counts().begin()));

    // A table whose entry is a hash of the cell index, so a wrong cell shows.
    std::vector<std::uint8_t> table(static_cast<std::size_t>(grid.cells()));
    for (std::size_t c = 0; c < table.size(); ++c) {
      table[c] = static_cast<std::uint8_t>((c * 2654435761U) >> 24);
    }
    std::vector<std::uint8_t> looked_up(points.size());
    from_points.lookup_assigned(table, looked_up);
    const rapteam::sdv::CellLocator locate(grid);
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(looked_up[i], table[static_cast<std::size_t>(locate.cell(points[i]))]) << i;
    }
    from_points.add({{1.0, 1.0}});
    EXPECT_THROW(from_points.lookup_assigned(table, looked_up), std::logic_error);
  }
}

}  // namespace
