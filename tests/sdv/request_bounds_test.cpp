// The bounds of an SDV request (issue 10, items 4, 6, 18 and 19): its size, its voter names, its
// distinct interest-function shapes, and sigma and the image sides checked in their own terms,
// each with a message that names the field; and the memory a request at the input limit takes.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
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

TEST(SdvSigma, ImageAreasThatNoDoubleHoldsAreRefusedNamingTheArea) {
  // Before: the sides themselves were limited to [1e-50, 1e50], refusing a valid 1e308-wide image.
  EXPECT_EQ(error_of(one_vote(R"("width": 1e308, "height": 1e308, "sigma": 1)")),
            "width x height: the image area 1e+308 x 1e+308 is larger than the largest double "
            "(1.7976931348623157e308)");
  EXPECT_EQ(error_of(one_vote(R"("width": 1e-300, "height": 1e-300, "sigma": 1e-301)")),
            "width x height: the image area 1e-300 x 1e-300 is smaller than 2^-1000 (9.33e-302), "
            "where densities per unit area overflow");
  EXPECT_EQ(error_of(one_vote(R"("width": 0, "height": 1, "sigma": 1)")),
            "width: must be positive, found 0");
}

// Runs a request and reads back its output.
nlohmann::json output_of(const std::string& json) {
  const ParsedRequest parsed = parse_analysis_request(json);
  EXPECT_TRUE(parsed) << parsed.error();
  if (!parsed) {
    return {};
  }
  const ImageAnalysis analysis = analyze_request(parsed.value());
  return nlohmann::json::parse(format_analysis(parsed.value(), analysis, 0.0, -1));
}

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// A request for a w x h image with votes at fractions of the sides, sigma `sigma`; with
// `covariance` (a, b, c), every vote has [[a, b], [b, c]] instead.
std::string scaled_request(double w, double h, double sigma, const double* covariance = nullptr) {
  const std::string shape = covariance == nullptr
                                ? std::string()
                                : R"(, "covariance": [[)" + number(covariance[0]) + ", " +
                                      number(covariance[1]) + "], [" + number(covariance[1]) +
                                      ", " + number(covariance[2]) + "]]";
  const double at[][2] = {{0.2, 0.5}, {0.25, 0.5}, {0.3, 0.5}, {0.75, 0.25}, {0.8, 0.3}};
  std::string votes;
  int i = 0;
  for (const auto& p : at) {
    votes += std::string(votes.empty() ? "" : ", ") + R"({"voter": "v)" + std::to_string(i++) +
             R"(", "x": )" + number(p[0] * w) + R"(, "y": )" + number(p[1] * h) + R"(, "t": 0)" +
             shape + "}";
  }
  return R"({"width": )" + number(w) + R"(, "height": )" + number(h) +
         R"(, "grid": 16, "sigma": )" + number(sigma) + R"(, "votes": [)" + votes + "]}";
}

// `a` is `b` with lengths times 2^ex along x and 2^ey along y: the same regions, votes and
// majority, and areas, bounding boxes and the threshold scaled exactly.
void expect_scaled(const nlohmann::json& a, const nlohmann::json& b, int ex, int ey) {
  ASSERT_FALSE(a.is_null());
  ASSERT_FALSE(b.is_null());
  EXPECT_EQ(a["majority"], b["majority"]);
  EXPECT_EQ(a["voters"], b["voters"]);
  EXPECT_EQ(a["collaboration"], b["collaboration"]);
  EXPECT_EQ(std::ldexp(a["threshold"].get<double>(), ex + ey), b["threshold"].get<double>());
  ASSERT_EQ(a["regions"].size(), b["regions"].size());
  for (std::size_t i = 0; i < a["regions"].size(); ++i) {
    const nlohmann::json& ra = a["regions"][i];
    const nlohmann::json& rb = b["regions"][i];
    EXPECT_EQ(ra["cells"], rb["cells"]);
    EXPECT_EQ(ra["votes"], rb["votes"]);
    EXPECT_EQ(ra["density_ratio"], rb["density_ratio"]);
    EXPECT_EQ(std::ldexp(ra["area"].get<double>(), -(ex + ey)), rb["area"].get<double>());
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(std::ldexp(ra["bbox"][k].get<double>(), k % 2 == 0 ? -ex : -ey),
                rb["bbox"][k].get<double>());
    }
  }
}

TEST(SdvScale, ALargeImageGivesTheAnswerOfTheUnitImageScaledBackExactly) {
  // 2^200 x 2^190 against the unscaled 1 x 2^-10 image: the rescaled analysis is the unchanged one.
  const nlohmann::json unit = output_of(scaled_request(1.0, 0x1p-10, 0.05));
  expect_scaled(output_of(scaled_request(0x1p200, 0x1p190, 0x1p200 * 0.05)), unit, 200, 200);
  EXPECT_FALSE(unit["majority"].is_null());
}

TEST(SdvScale, ACorrelatedCovarianceOnALargeImageIsRescaledExactly) {
  const double unit_shape[] = {0.0025, 0.0003, 0.0016};
  const double k2 = 0x1p400;  // (2^200)^2
  const double large_shape[] = {unit_shape[0] * k2, unit_shape[1] * k2, unit_shape[2] * k2};
  const nlohmann::json unit = output_of(scaled_request(1.0, 0x1p-10, 0.05, unit_shape));
  expect_scaled(output_of(scaled_request(0x1p200, 0x1p190, 0x1p200 * 0.05, large_shape)), unit, 200,
                200);
  EXPECT_FALSE(unit["majority"].is_null());
}

TEST(SdvScale, ATinyImageGivesTheAnswerOfTheUnitImageScaledBackExactly) {
  const nlohmann::json unit = output_of(scaled_request(1.0, 0x1p-10, 0.05));
  expect_scaled(output_of(scaled_request(0x1p-200, 0x1p-210, 0x1p-200 * 0.05)), unit, -200, -200);
}

TEST(SdvScale, A1e308WideImageGivesTheAnswerOfTheSameImageScaledDownExactly) {
  // 2^1023 (about 9e307) x 2^-23 against 2^23 x 2^-1023 (the same image times 2^-1000): only an
  // image this thin has an area a double holds.
  const nlohmann::json wide = output_of(scaled_request(0x1p1023, 0x1p-23, 0x1p1020));
  const nlohmann::json narrow = output_of(scaled_request(0x1p23, 0x1p-1023, 0x1p20));
  expect_scaled(wide, narrow, 1000, 1000);
  ASSERT_FALSE(wide["majority"].is_null());
  EXPECT_TRUE(wide["voters"][0]["in_majority"].get<bool>());
  const nlohmann::json exact = output_of(scaled_request(1e308, 1e-8, 1e307));
  EXPECT_FALSE(exact["majority"].is_null());
  EXPECT_GT(exact["threshold"].get<double>(), 0.0);
}

// The majority region exists, holds votes, and exactly its votes are reported in_majority.
void expect_majority_holding_votes(const nlohmann::json& out) {
  ASSERT_FALSE(out.is_null());
  ASSERT_FALSE(out["majority"].is_null());
  const nlohmann::json& region = out["regions"][out["majority"].get<int>() - 1];
  EXPECT_GT(region["votes"].get<int>(), 0);
  int in_majority = 0;
  for (const nlohmann::json& voter : out["voters"]) {
    in_majority += voter["in_majority"].get<bool>() ? 1 : 0;
  }
  EXPECT_EQ(in_majority, region["votes"].get<int>());
  EXPECT_GT(out["threshold"].get<double>(), 0.0);
  EXPECT_TRUE(std::isfinite(out["threshold"].get<double>()));
  EXPECT_GT(region["area"].get<double>(), 0.0);
  EXPECT_TRUE(std::isfinite(region["area"].get<double>()));
}

TEST(SdvScale, A1e308By1eMinus308ImageHasAMajorityHoldingItsVotes) {
  // Before: answered "majority: null" beside its votel; then refused as outside [1e-50, 1e50].
  for (const double sigma : {1e307, 1e300, 1e260}) {
    SCOPED_TRACE(sigma);
    expect_majority_holding_votes(output_of(scaled_request(1e308, 1e-308, sigma)));
  }
}

TEST(SdvScale, ATinyImageHasAMajorityHoldingItsVotes) {
  for (const double sigma : {0.05, 1e-30}) {
    SCOPED_TRACE(sigma);
    expect_majority_holding_votes(output_of(scaled_request(1e-300, 1.0, sigma)));
    expect_majority_holding_votes(output_of(scaled_request(1e-300, 0.1, sigma * 0.1)));
  }
}

TEST(SdvSigma, ImagesAtTheEndsOfTheSupportedRangeGiveAMajorityHoldingTheVote) {
  for (const char* side : {"1e50", "1e-50", "1e-9", "1e150", "1e-150"}) {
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
