// The JSON format of `rapteam sdv`: what it accepts, what it prints, and the message for every
// kind of bad input.
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <rapteam/sdv/json_format.hpp>

namespace {

using namespace rapteam::sdv;

std::string error_of(const std::string& json) {
  const ParsedRequest parsed = parse_analysis_request(json);
  EXPECT_FALSE(parsed) << json;
  return parsed.error();
}

TEST(SdvJsonFormat, ReadsTheIssueFormatWithDefaults) {
  const ParsedRequest parsed = parse_analysis_request(R"({
    "width": 640, "height": 480, "sigma": 12,
    "votes": [{"voter": "ann", "x": 100, "y": 100, "t": 1},
              {"voter": "bob", "x": 110, "y": 95, "t": 2, "sigma": 20},
              {"voter": "cy", "x": 105, "y": 108, "t": 3, "covariance": [[100, 20], [20, 50]]}]
  })");
  ASSERT_TRUE(parsed) << parsed.error();
  const AnalysisRequest& r = parsed.value();
  EXPECT_EQ(r.grid.cols, 160);
  EXPECT_EQ(r.grid.rows, 160);
  EXPECT_EQ(r.consensus.cut, Cut::volume);
  EXPECT_DOUBLE_EQ(r.consensus.ratio, 0.10);
  EXPECT_EQ(r.consensus.connectivity, Connectivity::eight);
  EXPECT_DOUBLE_EQ(r.covariance.xx, 144.0);
  ASSERT_EQ(r.votes.size(), 3u);
  EXPECT_FALSE(r.votes[0].covariance.has_value());
  EXPECT_DOUBLE_EQ(r.votes[1].covariance->yy, 400.0);
  EXPECT_DOUBLE_EQ(r.votes[2].covariance->xy, 20.0);
}

TEST(SdvJsonFormat, AVotersLaterVoteReplacesTheEarlierOne) {
  const ParsedRequest parsed = parse_analysis_request(R"({
    "width": 100, "height": 100, "sigma": 5,
    "votes": [{"voter": "ann", "x": 10, "y": 10, "t": 5},
              {"voter": "bob", "x": 50, "y": 50, "t": 1},
              {"voter": "ann", "x": 20, "y": 20, "t": 2},
              {"voter": "ann", "x": 80, "y": 80, "t": 9},
              {"voter": "bob", "x": 60, "y": 60, "t": 1}]
  })");
  ASSERT_TRUE(parsed) << parsed.error();
  const AnalysisRequest& r = parsed.value();
  EXPECT_EQ(r.votes_read, 5u);
  ASSERT_EQ(r.votes.size(), 2u);
  EXPECT_EQ(r.votes[0].voter, "ann");       // voters in order of first appearance
  EXPECT_DOUBLE_EQ(r.votes[0].at.x, 80.0);  // largest t, whatever the order in the file
  EXPECT_DOUBLE_EQ(r.votes[1].at.x, 60.0);  // equal t: the later one in the file
}

// replace_voters() (the flat table the command times) against the rule written out with a map,
// on 20,000 votes by 5,000 voters with names of 1 to 20 characters, many
// equal times.
TEST(SdvJsonFormat, ReplaceVotersKeepsEachVotersLatestVotelInOrderOfFirstAppearance) {
  std::mt19937 rng(7);
  std::string json = R"({"width": 100, "height": 100, "sigma": 5, "votes": [)";
  struct Read {
    std::string voter;
    double x, t;
  };
  std::vector<Read> read;
  for (int i = 0; i < 20000; ++i) {
    const unsigned id = rng() % 5000;
    std::string voter =
        std::string(1 + id % 20, 'a' + static_cast<char>(id % 26)) + std::to_string(id);
    const double x = static_cast<double>(rng() % 100);
    const double t = static_cast<double>(rng() % 50);
    json += (i ? "," : "") + std::string(R"({"voter":")") + voter + R"(","x":)" +
            std::to_string(x) + R"(,"y":1,"t":)" + std::to_string(t) + "}";
    read.push_back({voter, x, t});
  }
  json += "]}";
  std::map<std::string, std::size_t> slot;
  std::vector<Read> expected;
  for (const Read& r : read) {
    const auto [it, fresh] = slot.try_emplace(r.voter, expected.size());
    if (fresh) {
      expected.push_back(r);
    } else if (r.t >= expected[it->second].t) {
      expected[it->second] = r;
    }
  }
  ParsedRequest parsed_as_read = parse_analysis_request_as_read(json);
  ASSERT_TRUE(parsed_as_read) << parsed_as_read.error();
  AnalysisRequest as_read = std::move(parsed_as_read).value();
  ASSERT_EQ(as_read.votes.size(), 20000u);
  replace_voters(as_read);
  const ParsedRequest parsed = parse_analysis_request(json);
  ASSERT_TRUE(parsed) << parsed.error();
  for (const AnalysisRequest* r :
       std::initializer_list<const AnalysisRequest*>{&as_read, &parsed.value()}) {
    ASSERT_EQ(r->votes.size(), expected.size());
    ASSERT_EQ(r->points.size(), expected.size());
    EXPECT_EQ(r->votes_read, 20000u);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(r->votes[i].voter, expected[i].voter);
      EXPECT_EQ(r->votes[i].at.x, expected[i].x);
      EXPECT_EQ(r->points[i].x, expected[i].x);
      EXPECT_EQ(r->votes[i].t, expected[i].t);
    }
  }
}

// The replacement table's rare paths, forced through hashes given by hand (a request built without
// the parser may carry any): every voter's hash falls in the same bucket, so buckets fill and
// overflow into the next ones, and pairs of different voters share the whole 64-bit hash, so
// only the names tell them apart.
// Issue 16, fourth round: the parser numbers voters 0, 1, 2, ... in order of first appearance,
// and replace_voters() keeps slot v for voter v: the same votes as the rule by names, and the
// numbers afterwards are those of the kept votes.
TEST(SdvJsonFormat, TheParserNumbersVotersInOrderOfFirstAppearanceAndReplacementKeepsThatOrder) {
  const ParsedRequest parsed = parse_analysis_request_as_read(R"({"width": 100, "height": 100,
    "sigma": 5, "votes": [{"voter": "b", "x": 1, "y": 1, "t": 1},
                          {"voter": "a", "x": 2, "y": 1, "t": 1},
                          {"voter": "b", "x": 3, "y": 1, "t": 0.5},
                          {"voter": "c", "x": 4, "y": 1, "t": 1},
                          {"voter": "a", "x": 5, "y": 1, "t": 1},
                          {"voter": "bb", "x": 6, "y": 1, "t": 1}]})");
  ASSERT_TRUE(parsed) << parsed.error();
  AnalysisRequest request = parsed.value();
  EXPECT_EQ(request.voter_ids, (std::vector<std::uint32_t>{0, 1, 0, 2, 1, 3}));
  replace_voters(request);
  ASSERT_EQ(request.votes.size(), 4u);
  const std::vector<std::pair<std::string, double>> kept{{"b", 1}, {"a", 5}, {"c", 4}, {"bb", 6}};
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(request.votes[i].voter, kept[i].first) << i;
    EXPECT_EQ(request.votes[i].at.x, kept[i].second) << i;  // b's later vote has the smaller t
    EXPECT_EQ(request.points[i].x, kept[i].second) << i;
  }
  EXPECT_EQ(request.voter_ids, (std::vector<std::uint32_t>{0, 1, 2, 3}));
}

// Voter numbers that cannot be a first-appearance numbering (a number more than one above every
// number before it, as a request built by hand may carry) are not used: replacement goes by the
// names, and the numbers are corrected.
TEST(SdvJsonFormat, ReplaceVotersGoesByNamesWhenTheVoterNumbersAreNotAFirstAppearanceNumbering) {
  AnalysisRequest request;
  request.grid = {.width = 100, .height = 100, .cols = 10, .rows = 10};
  const std::vector<std::pair<std::string, double>> read{{"x", 1}, {"y", 2}, {"x", 3}, {"z", 4}};
  for (const auto& [voter, at] : read) {
    Votel v;
    v.voter = voter;
    v.at = {at, 1.0};
    v.t = at;
    request.votes.push_back(v);
    request.points.push_back(v.at);
  }
  for (const std::vector<std::uint32_t>& wrong :
       {std::vector<std::uint32_t>{0, 2, 1, 3}, std::vector<std::uint32_t>{1, 0, 1, 2},
        std::vector<std::uint32_t>{0, 0, 5, 1}}) {
    AnalysisRequest r = request;
    r.voter_ids = wrong;
    replace_voters(r);
    ASSERT_EQ(r.votes.size(), 3u);
    EXPECT_EQ(r.votes[0].voter, "x");
    EXPECT_EQ(r.votes[0].at.x, 3.0);
    EXPECT_EQ(r.points[0].x, 3.0);
    EXPECT_EQ(r.votes[1].voter, "y");
    EXPECT_EQ(r.votes[2].voter, "z");
    EXPECT_EQ(r.voter_ids, (std::vector<std::uint32_t>{0, 1, 2}));
  }
}

TEST(SdvJsonFormat, ReplaceVotersKeepsVotersApartWhoseHashesCollideOrWhoseBucketsAreFull) {
  AnalysisRequest request;
  request.grid = {.width = 100, .height = 100, .cols = 10, .rows = 10};
  struct Read {
    std::string voter;
    double x, t;
  };
  std::vector<Read> read;
  for (int round = 0; round < 3; ++round) {
    for (int id = 0; id < 200; ++id) {
      const double x = static_cast<double>((id * 7 + round * 13) % 100);
      const double t = round == 2 && id % 3 == 0 ? 0.5 : static_cast<double>(round);
      read.push_back({"voter-" + std::to_string(id), x, t});
      Votel v;
      v.voter = read.back().voter;
      v.at = {x, 1.0};
      v.t = t;
      request.votes.push_back(v);
      request.points.push_back(v.at);
      // Low 32 bits equal for all (one bucket); the top bits shared by voters 2k and 2k + 1.
      request.voter_hashes.push_back((static_cast<std::uint64_t>(id / 2) << 40) | 0x1234u);
    }
  }
  std::map<std::string, std::size_t> slot;
  std::vector<Read> expected;
  for (const Read& r : read) {
    const auto [it, fresh] = slot.try_emplace(r.voter, expected.size());
    if (fresh) {
      expected.push_back(r);
    } else if (r.t >= expected[it->second].t) {
      expected[it->second] = r;
    }
  }
  replace_voters(request);
  ASSERT_EQ(request.votes.size(), expected.size());
  ASSERT_EQ(request.points.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(request.votes[i].voter, expected[i].voter);
    EXPECT_EQ(request.votes[i].at.x, expected[i].x);
    EXPECT_EQ(request.points[i].x, expected[i].x);
    EXPECT_EQ(request.votes[i].t, expected[i].t);
  }
}

TEST(SdvJsonFormat, PrintsTheIssueFormat) {
  const ParsedRequest parsed = parse_analysis_request(R"({
    "width": 640, "height": 480, "grid": 160, "sigma": 10, "cut": "volume", "ratio": 0.1,
    "connectivity": 8,
    "votes": [{"voter": "a", "x": 150, "y": 150, "t": 1}, {"voter": "b", "x": 153, "y": 148, "t": 2},
              {"voter": "c", "x": 450, "y": 300, "t": 3}]
  })");
  ASSERT_TRUE(parsed) << parsed.error();
  const ImageAnalysis analysis = analyze_request(parsed.value());
  const auto out = nlohmann::ordered_json::parse(format_analysis(parsed.value(), analysis, 12.5));
  std::vector<std::string> keys;
  for (const auto& item : out.items()) {
    keys.push_back(item.key());
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"threshold", "regions", "majority", "collaboration",
                                            "voters", "elapsed_us"}));
  ASSERT_EQ(out["regions"].size(), 2u);
  const auto& first = out["regions"][0];
  std::vector<std::string> region_keys;
  for (const auto& item : first.items()) {
    region_keys.push_back(item.key());
  }
  EXPECT_EQ(region_keys,
            (std::vector<std::string>{"label", "cells", "area", "votes", "density_ratio", "bbox"}));
  EXPECT_EQ(first["label"], 1);
  EXPECT_EQ(first["votes"], 2);
  EXPECT_DOUBLE_EQ(first["area"].get<double>(), first["cells"].get<double>() * 4.0 * 3.0);
  EXPECT_EQ(first["bbox"].size(), 4u);
  EXPECT_EQ(out["majority"], 1);
  EXPECT_EQ(out["voters"][0]["voter"], "a");
  EXPECT_EQ(out["voters"][0]["in_majority"], true);
  EXPECT_EQ(out["voters"][2]["in_majority"], false);
  EXPECT_DOUBLE_EQ(out["elapsed_us"].get<double>(), 12.5);
}

TEST(SdvJsonFormat, NamesEveryKindOfBadInput) {
  const std::string head = R"("width": 640, "height": 480, "sigma": 10, )";
  const auto with_votes = [&](const std::string& votes) {
    return "{" + head + "\"votes\": " + votes + "}";
  };
  EXPECT_EQ(error_of(with_votes(R"([{"voter": "a", "x": 700, "y": 10, "t": 0}])")),
            "votes[0].x: 700 is outside the image width [0, 640]");
  EXPECT_EQ(error_of(with_votes(R"([{"voter": "a", "x": 7, "y": -1, "t": 0}])")),
            "votes[0].y: -1 is outside the image height [0, 480]");
  EXPECT_EQ(error_of(with_votes(R"([{"voter": "a", "x": 7, "y": 1, "t": 0, "sigma": -3}])")),
            "votes[0].sigma: sigma must be positive, found -3");
  EXPECT_EQ(error_of(R"({"width": 640, "height": 480, "sigma": -1, "votes": []})"),
            "sigma: sigma must be positive, found -1");
  EXPECT_EQ(error_of(with_votes(R"([{"voter": "a", "y": 1, "t": 0}])")),
            "votes[0]: missing field \"x\"");
  EXPECT_EQ(error_of(R"({"width": 640, "sigma": 3, "votes": []})"), "missing field \"height\"");
  EXPECT_EQ(error_of(with_votes("[]")),
            "votes: the vote list is empty; a voting image needs at least one vote");
  EXPECT_EQ(error_of(with_votes(R"({"voter": "a"})")), "votes: expected an array, found an object");
  EXPECT_EQ(error_of(with_votes(R"([{"voter": 7, "x": 1, "y": 1, "t": 0}])")),
            "votes[0].voter: expected a non-empty string, found a number");
  EXPECT_EQ(error_of(with_votes(R"([{"voter": "a", "x": "1", "y": 1, "t": 0}])")),
            "votes[0].x: expected a number, found a string");
  EXPECT_EQ(error_of(with_votes(R"([{"voter": "a", "x": 1, "y": 1, "t": 0, "sigam": 3}])")),
            "votes[0]: unknown field \"sigam\"; did you mean \"sigma\"?");
  EXPECT_EQ(error_of(R"({"width": 640, "height": 480, "sigma": 3, "raito": 0.2, "votes": []})"),
            "unknown field \"raito\"; did you mean \"ratio\"?");
  EXPECT_EQ(error_of(R"({"width": 640, "height": 480, "sigma": 3, "cut": "top", "votes": []})"),
            "cut: expected \"volume\" or \"peak\", found \"top\"");
  EXPECT_EQ(error_of(R"({"width": 640, "height": 480, "sigma": 3, "grid": 0, "votes": []})"),
            "grid: expected a whole number from 1 to 2048, found 0");
  EXPECT_EQ(error_of(R"({"width": 640, "height": 480, "sigma": 3, "grid": 16.5, "votes": []})"),
            "grid: expected a whole number from 1 to 2048, found 16.5");
  EXPECT_EQ(
      error_of(R"({"width": 640, "height": 480, "sigma": 3, "connectivity": 6, "votes": []})"),
      "connectivity: expected 4 or 8, found 6");
  EXPECT_EQ(error_of(R"({"width": 640, "height": 480, "sigma": 3, "ratio": 1.5, "votes": []})"),
            "ratio: must be between 0 and 1 (exclusive), found 1.5");
  EXPECT_EQ(
      error_of(
          R"({"width": 640, "height": 480, "votes": [{"voter": "a", "x": 1, "y": 1, "t": 0}]})"),
      "votes[0]: missing field \"sigma\" (give a top-level \"sigma\", or one per vote)");
  EXPECT_EQ(error_of(with_votes(
                R"([{"voter": "a", "x": 1, "y": 1, "t": 0, "covariance": [[4, 1], [2, 4]]}])")),
            "votes[0].covariance: the matrix must be symmetric ([0][1] == [1][0])");
  EXPECT_EQ(error_of(with_votes(
                R"([{"voter": "a", "x": 1, "y": 1, "t": 0, "covariance": [[1, 2], [2, 1]]}])")),
            "votes[0].covariance: the covariance must be positive definite (|xy| < sqrt(xx * yy))");
  EXPECT_EQ(
      error_of(with_votes(R"([{"voter": "a", "x": 1, "y": 1, "t": 0, "covariance": [1, 2, 3]}])")),
      "votes[0].covariance: expected a symmetric 2x2 matrix [[a, b], [b, c]]");
  EXPECT_EQ(
      error_of(with_votes(
          R"([{"voter": "a", "x": 1, "y": 1, "t": 0, "sigma": 1, "covariance": [[1, 0], [0, 1]]}])")),
      "votes[0]: give either \"sigma\" or \"covariance\", not both");
  EXPECT_EQ(error_of(with_votes(R"([{"voter": "a", "x": 1e999, "y": 1, "t": 0}])")),
            "malformed JSON: number overflow parsing '1e999'");
  EXPECT_EQ(error_of("[1, 2]"), "expected a JSON object at the top level, found an array");
  EXPECT_EQ(error_of(R"({"width": 0, "height": 480, "sigma": 3, "votes": []})"),
            "width: must be positive, found 0");
}

TEST(SdvJsonFormat, MalformedJsonSaysWhere) {
  const std::string truncated = error_of(R"({"width": 640, "height": )");
  EXPECT_EQ(truncated.rfind("malformed JSON: ", 0), 0u) << truncated;
  EXPECT_NE(truncated.find("column"), std::string::npos) << truncated;
  const std::string nan = error_of(R"({"width": NaN, "height": 480, "sigma": 3, "votes": []})");
  EXPECT_NE(nan.find("JSON has no NaN or Infinity"), std::string::npos) << nan;
  EXPECT_EQ(error_of("").rfind("malformed JSON: ", 0), 0u);
}

}  // namespace
