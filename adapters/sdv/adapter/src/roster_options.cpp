#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/sdv/covariance.hpp>
#include <rapteam/sdv_adapter/roster_options.hpp>

namespace rapteam::sdv_adapter {

namespace {

using Type = ParameterType;

AdapterManifest make_manifest() {
  AdapterManifest m;
  m.name = std::string(kCrowdAdapter);
  m.doc =
      "a crowd of voters that decides by spatial dynamic voting (rapteam::sdv_adapter::CrowdRap)";
  m.parameters = {
      {.name = "crowd",
       .may_be_empty = false,
       .default_value = "the RAP's id",
       .doc = "the crowd's name in the store and in reports"},
      {.name = "decides",
       .type = Type::Words,
       .default_value = "every capability it has",
       .doc = "the capabilities whose roles it decides"},
      {.name = "period",
       .type = Type::Number,
       .low = 0,
       .low_open = true,
       .high = 1e9,
       .default_value = "30",
       .doc = "seconds a voting period lasts",
       .expects = "a number of seconds greater than 0"},
      {.name = "retries",
       .type = Type::Integer,
       .low = 0,
       .high = 1000,
       .default_value = "2",
       .doc = "periods run again when a period ends without consensus",
       .expects = "a whole number from 0 to 1000"},
      {.name = "width",
       .type = Type::Number,
       .low = 0,
       .low_open = true,
       .high = 1e12,
       .default_value = "320",
       .doc = "the voting image's width",
       .expects = "a positive number"},
      {.name = "height",
       .type = Type::Number,
       .low = 0,
       .low_open = true,
       .high = 1e12,
       .default_value = "240",
       .doc = "the voting image's height",
       .expects = "a positive number"},
      {.name = "grid",
       .type = Type::Integer,
       .low = 1,
       .high = sdv::kMaxGridSide,
       .default_value = "160",
       .doc = "cells along each side of the image",
       .expects = fmt::format("a whole number from 1 to {}", sdv::kMaxGridSide)},
      {.name = "sigma",
       .type = Type::Number,
       .low = 0,
       .low_open = true,
       .default_value = "1/32 of the larger side",
       .doc = "a vote's spread (isotropic), in pixels",
       .expects = "a positive number no larger than 10^6 image sides"},
      {.name = "cut",
       .choices = {"volume", "peak"},
       .default_value = "volume",
       .doc = "how the consensus region is cut",
       .expects = "'volume' (seed 000) or 'peak' (seed 001)"},
      {.name = "ratio",
       .type = Type::Number,
       .low = 0,
       .low_open = true,
       .high = 1,
       .high_open = true,
       .default_value = "0.1",
       .doc = "the cut's ratio",
       .expects = "a number between 0 and 1"},
      {.name = "connectivity",
       .type = Type::Integer,
       .low = 4,
       .high = 8,
       .choices = {"4", "8"},
       .default_value = "8",
       .doc = "cell neighbourhood of the consensus region",
       .expects = "4 or 8"},
      {.name = "window",
       .type = Type::Integer,
       .low = 1,
       .high = 1'000'000,
       .default_value = "10",
       .doc = "periods in the leadership window",
       .expects = "a whole number from 1 to 1000000"},
      {.name = "alpha",
       .type = Type::Number,
       .low = 0,
       .low_open = true,
       .high = 1,
       .default_value = "0.1",
       .doc = "the leadership low-pass filter's weight",
       .expects = "a number greater than 0 and at most 1"},
      {.name = "belief",
       .may_be_empty = false,
       .default_value = "Consensus",
       .doc = "the class of the belief a decision posts"},
      {.name = "choice-field",
       .default_value = "choice",
       .doc = "the field of that belief that names the choice"},
      {.name = "candidate-class", .doc = "the belief class whose instances are the candidates"},
      {.name = "candidate-key", .doc = "the field that names a candidate in those beliefs"},
      {.name = "candidates", .doc = "fixed candidates, 'name@x,y' separated by white space"},
      {.name = "store", .doc = "an SQLite file that keeps every vote and decision"},
      {.name = "max-votes-per-voter",
       .type = Type::Integer,
       .low = 1,
       .high = 1'000'000,
       .default_value = "1000",
       .doc = "votes one voter may cast in a period",
       .expects = "a whole number from 1 to 1000000"},
  };
  return m;
}

using Parameters = ParameterReader;

// "left@40,120 ahead@160,60": a name, '@', x, ',', y, each entry separated by white space.
std::vector<Candidate> parse_candidates(const Parameters& p, const std::string& text) {
  std::vector<Candidate> out;
  for (const std::string& word : split_words(text)) {
    const auto at = word.find('@');
    const auto comma = word.find(',', at == std::string::npos ? 0 : at);
    Candidate c;
    bool ok = at != std::string::npos && at > 0 && comma != std::string::npos;
    if (ok) {
      c.name = word.substr(0, at);
      const char* x0 = word.data() + at + 1;
      const char* x1 = word.data() + comma;
      const char* y1 = word.data() + word.size();
      auto rx = std::from_chars(x0, x1, c.at.x);
      auto ry = std::from_chars(x1 + 1, y1, c.at.y);
      ok = rx.ec == std::errc() && rx.ptr == x1 && ry.ec == std::errc() && ry.ptr == y1 &&
           std::isfinite(c.at.x) && std::isfinite(c.at.y);
    }
    if (!ok) {
      p.fail("parameter 'candidates': expected entries like 'left@40,120' (name@x,y), found '" +
             word + "'");
    }
    for (const Candidate& seen : out) {
      if (seen.name == c.name) {
        p.fail("parameter 'candidates': candidate '" + c.name + "' is listed twice");
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

const AdapterManifest& crowd_manifest() {
  static const AdapterManifest manifest = make_manifest();
  return manifest;
}

void register_adapters(proxy::AdapterRegistry& registry) {
  registry.add(crowd_manifest(),
               [](const top::RapSpec& spec, const std::shared_ptr<const top::Roster>& /*roster*/) {
                 return std::unique_ptr<RapAdapter>(make_crowd_rap(spec));
               });
}

CrowdRapOptions crowd_rap_options(const top::RapSpec& spec) {
  const Parameters p(crowd_manifest(), spec.parameters, spec.where, "crowd RAP", spec.id);
  CrowdRapOptions o;
  o.crowd = p.string("crowd", spec.id);

  sdv::SessionOptions& session = o.analysis.session;
  // Seed 001 V: the tele-actor's camera captures 320 x 240.
  session.grid.width = p.number("width", 320.0);
  session.grid.height = p.number("height", 240.0);
  const int grid = p.integer("grid", 160);
  session.grid.cols = grid;
  session.grid.rows = grid;
  const double side = std::max(session.grid.width, session.grid.height);
  // The papers give no sigma; 1/32 of the larger side is 10 px on seed 001's 320 x 240 image,
  // a click's worth of uncertainty, and spans 5 cells of the seed's 160-cell grid.
  const double sigma = p.number("sigma", side / 32.0);
  if (sigma > side * sdv::kMaxSigmaPerImageSide) {
    p.fail("parameter 'sigma' must be " + crowd_manifest().find("sigma")->expectation() +
           "; found '" + *p.text("sigma") + "'");
  }
  session.covariance = sdv::Covariance::isotropic(sigma);

  if (const std::string* cut = p.text("cut")) {
    session.consensus.cut = *cut == "peak" ? sdv::Cut::peak : sdv::Cut::volume;
  }
  session.consensus.ratio = p.number("ratio", 0.10);
  const int connectivity = p.integer("connectivity", 8);
  session.consensus.connectivity =
      connectivity == 4 ? sdv::Connectivity::four : sdv::Connectivity::eight;

  o.analysis.leadership.window = static_cast<std::size_t>(p.integer("window", 10));
  o.analysis.leadership.alpha = p.number("alpha", 0.1);
  o.max_votes_per_voter = p.integer("max-votes-per-voter", 1000);

  DecisionSpec common;
  const auto period = checked_seconds(p.number("period", 30.0));
  if (!period || *period <= Duration::zero()) {
    p.fail("parameter 'period' must be at least a microsecond and at most 1e9 seconds");
  }
  common.period = *period;
  common.retries = p.integer("retries", 2);
  common.beliefs.decision_class = p.string("belief", "Consensus");
  common.beliefs.choice_field = p.string("choice-field", "choice");
  common.beliefs.candidate_class = p.string("candidate-class", "");
  common.beliefs.candidate_key = p.string("candidate-key", "");
  if (const std::string* text = p.text("candidates")) {
    common.candidates = fixed_candidates(parse_candidates(p, *text));
  }

  std::vector<std::string> decides;
  if (p.text("decides") != nullptr) {
    decides = p.words("decides");
    if (decides.empty()) {
      p.fail("parameter 'decides' names no capability");
    }
  } else {
    for (const auto& [capability, value] : spec.capabilities) {
      if (value > 0.0) {
        decides.push_back(capability);
      }
    }
    if (decides.empty()) {
      p.fail(
          "it has no capability, so it would decide nothing: give it a <Capability> (e.g. "
          "DecideDirection) or a 'decides' parameter");
    }
  }
  for (const std::string& capability : decides) {
    if (o.decision(capability) != nullptr) {
      p.fail("parameter 'decides' names '" + capability + "' twice");
    }
    DecisionSpec d = common;
    d.capability = capability;
    o.decisions.push_back(std::move(d));
  }

  if (const std::string* file = p.text("store")) {
    if (file->empty()) {
      p.fail("parameter 'store' must name a file");
    }
    o.store = std::make_shared<sdv::SdvStore>(*file);
  }
  // The image must be usable before anything is built on it.
  try {
    sdv::validate(session.grid);
  } catch (const std::invalid_argument& e) {
    p.fail(e.what());
  }
  return o;
}

std::unique_ptr<CrowdRap> make_crowd_rap(const top::RapSpec& spec) {
  if (spec.adapter != kCrowdAdapter) {
    return nullptr;
  }
  return std::make_unique<CrowdRap>(crowd_rap_options(spec));
}

}  // namespace rapteam::sdv_adapter
