// What a frame-selection problem may cost (issue 10, items 5, 6 and 19): polygon size, the
// search's work estimated up front, lattice-limit messages that name the cause, and the memory a
// problem at the input limit takes.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/camera/frame_json.hpp>
#include <rapteam/camera/frame_selection.hpp>
#include <rapteam/camera/lattice.hpp>

namespace {

using namespace rapteam::camera;
using ::testing::HasSubstr;
using ::testing::Not;

// A comb: `teeth` teeth of height `height` across [0, width], on a bar below y = 0.
std::vector<Point> comb(int teeth, double width, double height) {
  std::vector<Point> v;
  const double dx = width / teeth;
  for (int i = 0; i < teeth; ++i) {
    const double x = i * dx;
    v.push_back({x, i == 0 ? -10.0 : 0.0});
    v.push_back({x, height});
    v.push_back({x + dx / 2, height});
    v.push_back({x + dx / 2, 0});
  }
  v.push_back({width, 0});
  v.push_back({width, -10});
  return v;
}

TEST(SearchBounds, ACombWhoseBoundaryWorkExceedsTheLimitIsRefusedBeforeTheSearch) {
  // 50,000 vertices on a lattice the limits allow: layers x boundary length was minutes of work.
  Problem problem;
  problem.camera = Camera{1000, 1000, 7, 60, 4, 3};
  auto polygon = Polygon::make(comb(12500, 1000, 900));
  ASSERT_TRUE(polygon) << polygon.error();
  problem.requests.push_back({std::move(polygon).value(), 10});
  SearchOptions options;
  options.threads = 1;
  try {
    (void)select_frame(problem, options);
    FAIL() << "expected InputError";
  } catch (const rapteam::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cell visits"));
    EXPECT_THAT(e.what(), HasSubstr("requests[0] has the longest boundary"));
  }
}

TEST(SearchBounds, APolygonWithMoreVerticesThanTheLimitIsRefused) {
  std::vector<Point> many;
  for (std::size_t i = 0; i <= kMaxPolygonVertices; ++i) {
    const double a = 6.283185307179586 * static_cast<double>(i) / (kMaxPolygonVertices + 1);
    many.push_back({100 * std::cos(a), 100 * std::sin(a)});
  }
  const auto polygon = Polygon::make(many);
  ASSERT_FALSE(polygon);
  EXPECT_THAT(polygon.error(), HasSubstr("more than the limit of 65536"));
}

std::string lattice_error(const Camera& camera, double epsilon) {
  try {
    (void)Lattice::for_bound(camera, epsilon);
  } catch (const rapteam::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected InputError";
  return {};
}

TEST(SearchBounds, ALatticeLimitNamesTheSmallestEpsilonThatFitsWhenThereIsOne) {
  const std::string error = lattice_error(Camera{500, 500, 40, 80, 4, 3}, 1e-6);
  EXPECT_THAT(error, HasSubstr("use a larger epsilon (at least"));
}

TEST(SearchBounds, ALatticeLimitCausedByTheAspectOrZminDoesNotAdviseEpsilon) {
  // Before: "use a larger epsilon" though no epsilon below 1 would have helped enough.
  const std::string by_aspect = lattice_error(Camera{1000, 1000, 40, 40, 1e-6, 3}, 0.1);
  EXPECT_THAT(by_aspect, HasSubstr("no epsilon up to 0.5 fits"));
  EXPECT_THAT(by_aspect, HasSubstr("use a larger zmin, kx or ky"));
  EXPECT_THAT(by_aspect, Not(HasSubstr("use a larger epsilon")));
  const std::string by_zoom_range = lattice_error(Camera{0, 0, 1e-5, 1e4, 4, 3}, 0.1);
  EXPECT_THAT(by_zoom_range, HasSubstr("the zoom range is too long"));
  EXPECT_THAT(by_zoom_range, Not(HasSubstr("use a larger epsilon")));
}

TEST(FrameMemoryBudget, AProblemAtTheInputLimitStaysWithinTheDocumentedBudget) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP()
      << "a sanitizer's shadow memory is not the program's: the budget is for release builds";
#endif
  // The input limit filled with the smallest requests (the most JSON values per byte), parsed
  // and searched in a child (docs/frame-selection.md, "Memory budget": at most 1 GiB).
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::string text = R"({"w": 100, "h": 100, "zmin": 50, "zmax": 50, "eps": 0.5, "requests": [)";
    const std::string request = R"({"polygon":[[0,0],[1,0],[0,1]],"z":1})";
    while (text.size() + request.size() + 3 <= kMaxQueryBytes) {
      text += request + ",";
    }
    text.back() = ']';
    text += "}";
    text.append(kMaxQueryBytes - text.size(), ' ');
    const auto query = parse_frame_query(text);
    if (!query) {
      _exit(2);
    }
    SearchOptions options = query.value().options;
    options.threads = 1;
    const SearchResult result = select_frame(query.value().problem, options);
    _exit(result.evaluated > 0 ? 0 : 3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  EXPECT_LE(static_cast<long long>(usage.ru_maxrss) * 1024, 1LL << 30)
      << "peak " << usage.ru_maxrss / 1024 << " MiB";
}

}  // namespace
