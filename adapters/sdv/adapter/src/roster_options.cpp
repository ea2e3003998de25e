#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <rapteam/sdv/covariance.hpp>
#include <rapteam/sdv_adapter/roster_options.hpp>
#include <rapteam/core/diagnostic.hpp>

namespace rapteam::sdv_adapter {

namespace {

const std::vector<std::string>& known_parameters() {
  static const std::vector<std::string> names = {
      "crowd",           "decides",       "period",     "retries", "width",
      "height",          "grid",          "sigma",      "cut",     "ratio",
      "connectivity",    "window",        "alpha",      "belief",  "choice-field",
      "candidate-class", "candidate-key", "candidates", "store",   "max-votes-per-voter"};
  return names;
}

// Reads one RAP's parameters, each at most once, with errors that say where and what.
class Parameters {
 public:
  explicit Parameters(const top::RapSpec& spec) : spec_(spec) {
    for (const auto& [name, value] : spec.parameters) {
      const auto& known = known_parameters();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::string message = "unknown parameter '" + name + "'";
        if (auto near = rapteam::did_you_mean(name, known)) {
          message += "; did you mean '" + *near + "'?";
        } else {
          message += "; a crowd RAP knows " + join(known);
        }
        fail(message);
      }
    }
  }

  [[nodiscard]] const std::string* text(std::string_view name) const {
    auto it = spec_.parameters.find(name);
    return it == spec_.parameters.end() ? nullptr : &it->second;
  }

  [[nodiscard]] std::string string(std::string_view name, std::string fallback) const {
    const std::string* value = text(name);
    return value ? *value : fallback;
  }

  /// A finite number in [low, high] (exclusive bounds when `open`).
  [[nodiscard]] double number(std::string_view name, double fallback, double low, double high,
                              bool open_low, const char* what) const {
    const std::string* value = text(name);
    if (value == nullptr) {
      return fallback;
    }
    double out = 0.0;
    const char* end = value->data() + value->size();
    auto [ptr, ec] = std::from_chars(value->data(), end, out);
    const bool ok = !value->empty() && ec == std::errc() && ptr == end && std::isfinite(out) &&
                    (open_low ? out > low : out >= low) && out <= high;
    if (!ok) {
      fail("parameter '" + std::string(name) + "' must be " + what + "; found '" + *value + "'");
    }
    return out;
  }

  [[nodiscard]] int integer(std::string_view name, int fallback, int low, int high) const {
    const std::string* value = text(name);
    if (value == nullptr) {
      return fallback;
    }
    int out = 0;
    const char* end = value->data() + value->size();
    auto [ptr, ec] = std::from_chars(value->data(), end, out);
    if (value->empty() || ec != std::errc() || ptr != end || out < low || out > high) {
      fail("parameter '" + std::string(name) + "' must be a whole number from " +
           std::to_string(low) + " to " + std::to_string(high) + "; found '" + *value + "'");
    }
    return out;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw std::invalid_argument(spec_.where.str() + ": crowd RAP '" + spec_.id + "': " + message);
  }

  static std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) {
      out += (out.empty() ? "" : ", ") + n;
    }
    return out;
  }

 private:
  const top::RapSpec& spec_;
};

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) {
      ++j;
    }
    if (j > i) {
      out.push_back(text.substr(i, j - i));
    }
    i = j;
  }
  return out;
}

// "left@40,120 ahead@160,60": a name, '@', x, ',', y, each entry separated by white space.
std::vector<Candidate> parse_candidates(const Parameters& p, const std::string& text) {
  std::vector<Candidate> out;
  for (const std::string& word : words(text)) {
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

CrowdRapOptions crowd_rap_options(const top::RapSpec& spec) {
  const Parameters p(spec);
  CrowdRapOptions o;
  o.crowd = p.string("crowd", spec.id);
  if (o.crowd.empty()) {
    p.fail("parameter 'crowd' must not be empty");
  }

  sdv::SessionOptions& session = o.analysis.session;
  // Seed 001 V: the tele-actor's camera captures 320 x 240.
  session.grid.width = p.number("width", 320.0, 0.0, 1e12, true, "a positive number");
  session.grid.height = p.number("height", 240.0, 0.0, 1e12, true, "a positive number");
  const int grid = p.integer("grid", 160, 1, sdv::kMaxGridSide);
  session.grid.cols = grid;
  session.grid.rows = grid;
  const double side = std::max(session.grid.width, session.grid.height);
  // The papers give no sigma; 1/32 of the larger side is 10 px on seed 001's 320 x 240 image,
  // a click's worth of uncertainty, and spans 5 cells of the seed's 160-cell grid.
  const double sigma = p.number("sigma", side / 32.0, 0.0, side * sdv::kMaxSigmaPerImageSide, true,
                                "a positive number no larger than 10^6 image sides");
  session.covariance = sdv::Covariance::isotropic(sigma);

  if (const std::string* cut = p.text("cut")) {
    if (*cut == "volume") {
      session.consensus.cut = sdv::Cut::volume;
    } else if (*cut == "peak") {
      session.consensus.cut = sdv::Cut::peak;
    } else {
      p.fail("parameter 'cut' must be 'volume' (seed 000) or 'peak' (seed 001); found '" + *cut +
             "'");
    }
  }
  session.consensus.ratio = p.number("ratio", 0.10, 0.0, 1.0, true, "a number between 0 and 1");
  if (session.consensus.ratio >= 1.0) {
    p.fail("parameter 'ratio' must be a number between 0 and 1; found '" + *p.text("ratio") + "'");
  }
  const int connectivity = p.integer("connectivity", 8, 4, 8);
  if (connectivity != 4 && connectivity != 8) {
    p.fail("parameter 'connectivity' must be 4 or 8; found '" + *p.text("connectivity") + "'");
  }
  session.consensus.connectivity =
      connectivity == 4 ? sdv::Connectivity::four : sdv::Connectivity::eight;

  o.analysis.leadership.window = static_cast<std::size_t>(p.integer("window", 10, 1, 1'000'000));
  o.analysis.leadership.alpha =
      p.number("alpha", 0.1, 0.0, 1.0, true, "a number greater than 0 and at most 1");
  o.max_votes_per_voter = p.integer("max-votes-per-voter", 1000, 1, 1'000'000);

  DecisionSpec common;
  common.period =
      seconds(p.number("period", 30.0, 0.0, 1e9, true, "a number of seconds greater than 0"));
  if (common.period <= Duration::zero()) {
    p.fail("parameter 'period' must be at least a microsecond");
  }
  common.retries = p.integer("retries", 2, 0, 1000);
  common.beliefs.decision_class = p.string("belief", "Consensus");
  if (common.beliefs.decision_class.empty()) {
    p.fail("parameter 'belief' must not be empty");
  }
  common.beliefs.choice_field = p.string("choice-field", "choice");
  common.beliefs.candidate_class = p.string("candidate-class", "");
  common.beliefs.candidate_key = p.string("candidate-key", "");
  if (const std::string* text = p.text("candidates")) {
    common.candidates = fixed_candidates(parse_candidates(p, *text));
  }

  std::vector<std::string> decides;
  if (const std::string* text = p.text("decides")) {
    decides = words(*text);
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
