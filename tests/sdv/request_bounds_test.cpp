// The bounds of an SDV request (issue 10, items 4, 6, 18 and 19): its size, its voter names, its
// distinct interest-function shapes, and sigma and the image sides checked in their own terms,
// each with a message that names the field; and the memory a request at the input limit takes.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/sdv/ensemble.hpp>
#include <rapteam/sdv/json_format.hpp>

namespace {

using namespace rapteam::sdv;

std::string error_of(const std::string& json) {
  const ParsedRequest parsed = parse_analysis_request(json);
  EXPECT_FALSE(parsed) << json.substr(0, 200);
  return parsed.error();
}

std::string one_vote(const std::string& top, const std::string& vote_extra = "") {
  return R"({)" + top + R"(, "votes": [{"voter": "a", "x": 0, "y": 0, "t": 0)" + vote_extra + "}]}";
}

TEST(SdvRequestBounds, ARequestLargerThanTheInputLimitIsRefusedBeforeParsing) {
  std::string text = one_vote(R"("width": 10, "height": 10, "sigma": 1)");
  text.append(kMaxRequestBytes + 1 - text.size(), ' ');
  EXPECT_NE(error_of(text).find("more than the limit of 96 MiB"), std::string::npos);
}

TEST(SdvRequestBounds, AVoterNameLongerThanTheLimitIsRefusedNamingTheVote) {
  const std::string name(kMaxVoterNameBytes + 1, 'n');
  const std::string text = R"({"width": 10, "height": 10, "sigma": 1, "votes": [{"voter": ")" +
                           name + R"(", "x": 0, "y": 0, "t": 0}]})";
  EXPECT_EQ(error_of(text), "votes[0].voter: a name of 257 bytes; at most 256");
  const std::string fits = R"({"width": 10, "height": 10, "sigma": 1, "votes": [{"voter": ")" +
                           std::string(kMaxVoterNameBytes, 'n') + R"(", "x": 0, "y": 0, "t": 0}]})";
  EXPECT_TRUE(parse_analysis_request(fits));
}

std::string votes_with_sigmas(int n) {
  std::string text = R"({"width": 640, "height": 480, "grid": 2048, "sigma": 10, "votes": [)";
  for (int i = 0; i < n; ++i) {
    text += (i ? "," : "") + std::string(R"({"voter": "v)") + std::to_string(i) +
            R"(", "x": 5, "y": 5, "t": 0, "sigma": )" + std::to_string(11 + i) + "}";
  }
  return text + "]}";
}

TEST(SdvRequestBounds, MoreDistinctShapesThanTheLimitAreRefusedAtTheVoteThatCrossesIt) {
  // The top-level sigma is the first shape, so vote 255 brings the 257th.
  EXPECT_TRUE(parse_analysis_request(votes_with_sigmas(static_cast<int>(kMaxShapes) - 1)));
  const std::string error = error_of(votes_with_sigmas(static_cast<int>(kMaxShapes)));
  EXPECT_EQ(error.rfind("votes[255].sigma: more than 256 distinct interest-function shapes", 0), 0U)
      << error;
}

TEST(SdvRequestBounds, ShapeTablesBeyondTheMemoryLimitAreRefusedNamingTheVote) {
  // Correlated shapes of about 1000 x 1000 cells: 16 MB of tables each, so the 17th passes 256 MB.
  std::string text = R"({"width": 480, "height": 480, "grid": 2048, "sigma": 10, "votes": [)";
  for (int i = 0; i < 20; ++i) {
    text += (i ? "," : "") + std::string(R"({"voter": "v)") + std::to_string(i) +
            R"(", "x": 5, "y": 5, "t": 0, "covariance": [[)" + std::to_string(850 + i) +
            ", 100], [100, 850]]}";
  }
  text += "]}";
  const std::string error = error_of(text);
  EXPECT_NE(error.find("].covariance: the distinct interest-function shapes so far need"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("more than the limit of 256 MiB"), std::string::npos) << error;
}

TEST(SdvRequestBounds, ACorrelatedShapeTooWideForTheGridIsAnInputErrorNamingTheVote) {
  // Before: accepted by the parser, then the analysis threw (exit 2, no field).
  const std::string error = error_of(one_vote(R"("width": 640, "height": 480, "grid": 2048,
      "sigma": 10)",
                                              R"(, "covariance": [[40000, 100], [100, 40000]])"));
  EXPECT_EQ(error.rfind("votes[0].covariance: this correlated covariance spans too many cells", 0),
            0U)
      << error;
}

TEST(SdvRequestBounds, TheEnsembleRefusesMoreShapesAtOnceThanTheLimit) {
  Ensemble ensemble(ImageGrid{640, 480, 64, 64, 1}, Covariance::isotropic(10));
  for (std::size_t i = 1; i < kMaxShapes; ++i) {
    (void)ensemble.kernel(Covariance::isotropic(10.0 + static_cast<double>(i)));
  }
  EXPECT_THROW((void)ensemble.kernel(Covariance::isotropic(1000)), std::invalid_argument);
}

TEST(SdvSigma, AHugeSigmaIsTooLargeAndASubnormalOneTooSmallNotNonFiniteOrNonPositive) {
  EXPECT_EQ(error_of(one_vote(R"("width": 100, "height": 100, "sigma": 1e300)")),
            "sigma: sigma is too large: at most 1e6 times the larger image side, found 1e+300");
  EXPECT_EQ(error_of(one_vote(R"("width": 100, "height": 100, "sigma": 1e-310)"))
                .rfind("sigma: sigma is too small: at least 1e-50 times the larger image side", 0),
            0U);
  EXPECT_EQ(
      error_of(one_vote(R"("width": 100, "height": 100, "sigma": 1)", R"(, "sigma": 1e300)")),
      "votes[0].sigma: sigma is too large: at most 1e6 times the larger image side, found 1e+300");
  EXPECT_EQ(error_of(one_vote(R"("width": 100, "height": 100, "sigma": 0)")),
            "sigma: sigma must be positive, found 0");
}

TEST(SdvSigma, ImageSidesOutsideTheSupportedRangeAreRefusedNamingTheSide) {
  // Before: a 1e308 x 1e-308 image was accepted and answered "majority: null" beside its votel.
  EXPECT_EQ(error_of(one_vote(R"("width": 1e308, "height": 1e-308, "sigma": 1)")),
            "width: 1e+308 is outside the supported image sides [1e-50, 1e50]");
  EXPECT_EQ(error_of(one_vote(R"("width": 10, "height": 1e-308, "sigma": 1)")),
            "height: 1e-308 is outside the supported image sides [1e-50, 1e50]");
}

TEST(SdvSigma, ImagesAtTheEndsOfTheSupportedRangeGiveAMajorityHoldingTheVote) {
  for (const char* side : {"1e50", "1e-50", "1e-9"}) {
    const std::string s = side;
    // Every vote has its own sigma (no default) a tenth of the side.
    const ParsedRequest parsed = parse_analysis_request(
        R"({"width": )" + s + R"(, "height": )" + s + R"(, "votes": [{"voter": "a", "x": 0, "y": 0,
        "t": 0, "sigma": )" +
        s + R"( }]})");
    ASSERT_TRUE(parsed) << side << ": " << parsed.error();
    const ImageAnalysis analysis = analyze_request(parsed.value());
    ASSERT_TRUE(analysis.consensus.majority.has_value()) << side;
    EXPECT_EQ(analysis.in_majority[0], 1) << side;
  }
}

// Peak resident memory, in bytes, of a child that runs `work` (the children's maximum is the
// largest of the children waited for, and this is this process's only child).
template <typename Work>
long long child_peak_bytes(Work work) {
  const pid_t child = fork();
  if (child == 0) {
    _exit(work() ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child failed";
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;
}

TEST(SdvMemoryBudget, ARequestAtTheInputLimitStaysWithinTheDocumentedBudget) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP()
      << "a sanitizer's shadow memory is not the program's: the budget is for release builds";
#endif
  // The densest request the format allows: the input limit filled with the shortest votes, each
  // by its own voter, on the finest grid (docs/sdv.md, "Memory budget": at most 2.5 GiB).
  const long long peak = child_peak_bytes([] {
    std::string text = R"({"width": 640, "height": 480, "grid": 2048, "sigma": 10, "votes": [)";
    char vote[64];
    for (unsigned i = 0;; ++i) {
      const int n = std::snprintf(vote, sizeof vote, R"(%s{"voter":"%x","x":1,"y":1,"t":1})",
                                  i ? "," : "", i);
      if (text.size() + static_cast<std::size_t>(n) + 2 > kMaxRequestBytes) {
        break;
      }
      text.append(vote, static_cast<std::size_t>(n));
    }
    text += "]}";
    text.append(kMaxRequestBytes - text.size(), ' ');
    ParsedRequest parsed = parse_analysis_request_as_read(text);
    if (!parsed) {
      return false;
    }
    AnalysisRequest request = std::move(parsed).value();
    replace_voters(request);
    const ImageAnalysis analysis = analyze_request(request);
    return format_analysis(request, analysis, 0.0, -1).size() > 0;
  });
  EXPECT_LE(peak, 5LL << 29) << "peak " << (peak >> 20) << " MiB";
}

}  // namespace
