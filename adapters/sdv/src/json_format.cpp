#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <nlohmann/json.hpp>

#include <rapteam/core/did_you_mean.hpp>
#include <rapteam/core/json.hpp>
#include <rapteam/sdv/json_format.hpp>
#include <rapteam/sdv/request_analyzer.hpp>

#include "kernel.hpp"
#include "voter_numbering.hpp"

namespace rapteam::sdv {

namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// Thrown inside the parser only; parse_analysis_request turns it into an error message.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

template <std::size_t N>
void reject_unknown_keys(const Json& object, const std::array<std::string_view, N>& known,
                         const std::string& where) {
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    if (std::find(known.begin(), known.end(), key) != known.end()) {
      continue;
    }
    std::string message = where + "unknown field \"" + key + "\"";
    if (const auto best =
            rapteam::did_you_mean(key, std::vector<std::string_view>(known.begin(), known.end()))) {
      message += "; did you mean \"" + *best + "\"?";
    } else {
      std::string list;
      for (const std::string_view candidate : known) {
        list += (list.empty() ? "" : ", ") + std::string(candidate);
      }
      message += " (expected one of: " + list + ")";
    }
    throw InputError(message);
  }
}

const char* type_name(const Json& v) {
  if (v.is_null())
    return "null";
  if (v.is_boolean())
    return "a boolean";
  if (v.is_number())
    return "a number";
  if (v.is_string())
    return "a string";
  if (v.is_array())
    return "an array";
  return "an object";
}

double finite_number(const Json& v, const std::string& name) {
  if (!v.is_number()) {
    throw InputError(name + ": expected a number, found " + type_name(v));
  }
  const double d = v.get<double>();
  if (!std::isfinite(d)) {
    throw InputError(name + ": expected a finite number, found " + number_text(d));
  }
  return d;
}

double positive_number(const Json& v, const std::string& name) {
  const double d = finite_number(v, name);
  if (!(d > 0.0)) {
    throw InputError(name + ": must be positive, found " + number_text(d));
  }
  return d;
}

int integer_in(const Json& v, const std::string& name, int lo, int hi) {
  const double d = finite_number(v, name);
  if (d != std::floor(d) || d < lo || d > hi) {
    throw InputError(name + ": expected a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", found " + number_text(d));
  }
  return static_cast<int>(d);
}

const Json& required(const Json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) {
    throw InputError(where + "missing field \"" + key + "\"");
  }
  return *it;
}

// How the request's lengths map into the frame the analysis runs in (AnalysisRequest::scale_x,
// scale_y): multiplication by a power of two, exact while the result is a normal double (a
// subnormal side, scaled up, is exact too).
struct Frame {
  int ex = 0;
  int ey = 0;
  const ImageGrid* grid = nullptr;  // the grid in the frame

  [[nodiscard]] bool scaled() const { return ex != 0 || ey != 0; }
  // A variance along an axis of frame side `side`, capped where the normal is flat over that side
  // to within rounding (kMaxSigmaPerImageSide): a side much shorter than the other can be far
  // below sigma, whose bound is relative to the larger side.
  [[nodiscard]] static double capped(double variance, double side) {
    const double cap = kMaxSigmaPerImageSide * side;
    return variance <= cap * cap ? variance : cap * cap;
  }
  // `c` (input units, already checked) in the frame.
  [[nodiscard]] Covariance of(const Covariance& c) const {
    if (!scaled()) {
      return c;
    }
    const double xx = capped(std::ldexp(c.xx, -2 * ex), grid->width);
    const double yy = capped(std::ldexp(c.yy, -2 * ey), grid->height);
    const double xy =
        c.xy == 0.0 ? 0.0
                    : c.xy / (std::sqrt(c.xx) * std::sqrt(c.yy)) * (std::sqrt(xx) * std::sqrt(yy));
    const double exact_xy = std::ldexp(c.xy, -(ex + ey));
    const bool exact = xx == std::ldexp(c.xx, -2 * ex) && yy == std::ldexp(c.yy, -2 * ey);
    return {xx, exact ? exact_xy : xy, yy};
  }
  // The isotropic N(v, sigma^2 I) (input units, checked) in the frame: sigma is scaled per axis
  // before it is squared, so that a sigma near the largest double never overflows.
  [[nodiscard]] Covariance isotropic(double sigma) const {
    if (!scaled()) {
      return Covariance::isotropic(sigma);
    }
    const double sx = std::ldexp(sigma, -ex);
    const double sy = std::ldexp(sigma, -ey);
    return {capped(sx * sx, grid->width), 0.0, capped(sy * sy, grid->height)};
  }
};

Covariance covariance_of(const Json& v, const std::string& name, double image_side,
                         const Frame& frame) {
  const auto bad = [&name] {
    return InputError(name + ": expected a symmetric 2x2 matrix [[a, b], [b, c]]");
  };
  if (!v.is_array() || v.size() != 2 || !v[0].is_array() || !v[1].is_array() || v[0].size() != 2 ||
      v[1].size() != 2) {
    throw bad();
  }
  const double a = finite_number(v[0][0], name + "[0][0]");
  const double b = finite_number(v[0][1], name + "[0][1]");
  const double b2 = finite_number(v[1][0], name + "[1][0]");
  const double c = finite_number(v[1][1], name + "[1][1]");
  if (b != b2) {
    throw InputError(name + ": the matrix must be symmetric ([0][1] == [1][0])");
  }
  const Covariance cov{a, b, c};
  if (const std::string problem = covariance_problem(cov, image_side); !problem.empty()) {
    throw InputError(name + ": " + problem);
  }
  return frame.of(cov);
}

Covariance sigma_of(const Json& v, const std::string& name, double image_side, const Frame& frame) {
  const double sigma = finite_number(v, name);
  if (const std::string problem = sigma_problem(sigma, image_side); !problem.empty()) {
    throw InputError(name + ": " + problem + ", found " + number_text(sigma));
  }
  if (frame.scaled()) {
    return frame.isotropic(sigma);
  }
  const Covariance cov = Covariance::isotropic(sigma);
  if (const std::string problem = covariance_problem(cov, image_side); !problem.empty()) {
    throw InputError(name + ": " + problem);
  }
  return cov;
}

// The exponent that brings a side into [1, 2), or 0 when it is comfortable as it is.
int scale_exponent(double side) {
  return side >= kMinUnscaledSide && side <= kMaxUnscaledSide ? 0 : std::ilogb(side);
}

// The shapes the analysis will build kernels for, the default first, checked while parsing so
// that their bounds (Ensemble's kMaxShapes and kMaxShapeBytes, a correlated kernel's patch size)
// are reported at the vote that crosses them instead of failing the analysis later.
class ShapeBudget {
 public:
  ShapeBudget(const ImageGrid& grid, const KernelOptions& options)
      : grid_(grid), options_(options) {}

  // Throws InputError naming `where` when `c` is a new shape beyond the bounds.
  void add(const Covariance& c, const std::string& where) {
    if (!seen_.emplace(c.xx, c.xy, c.yy).second) {
      return;
    }
    if (seen_.size() > kMaxShapes) {
      throw InputError(where + ": more than " + std::to_string(kMaxShapes) +
                       " distinct interest-function shapes (sigma or covariance values, the "
                       "default included) in one request; give voters fewer distinct shapes");
    }
    if (std::string problem = detail::kernel_problem(grid_, c, options_); !problem.empty()) {
      throw InputError(where + ": " + problem);
    }
    bytes_ += detail::kernel_table_bytes(grid_, c, options_);
    if (bytes_ > kMaxShapeBytes) {
      throw InputError(where + ": the distinct interest-function shapes so far need " +
                       std::to_string(bytes_ >> 20) + " MiB of tables, more than the limit of " +
                       std::to_string(kMaxShapeBytes >> 20) +
                       " MiB; give voters fewer distinct shapes, or use a coarser grid or subcell");
    }
  }

 private:
  const ImageGrid& grid_;
  const KernelOptions& options_;
  std::set<std::tuple<double, double, double>> seen_;
  std::size_t bytes_ = 0;
};

constexpr std::array<std::string_view, 12> kTopLevelKeys = {
    "width",        "height", "grid",    "sigma",   "cut",       "ratio",
    "connectivity", "votes",  "subcell", "measure", "tolerance", "support_sigmas"};
constexpr std::array<std::string_view, 6> kVoteKeys = {"voter", "x",     "y",
                                                       "t",     "sigma", "covariance"};

AnalysisRequest parse(std::string_view text) {
  if (text.size() > kMaxRequestBytes) {
    throw InputError("the request is " + std::to_string(text.size()) + " bytes, more than the " +
                     "limit of " + std::to_string(kMaxRequestBytes >> 20) + " MiB");
  }
  Json root;
  try {
    root = rapteam::json::read(text);
  } catch (const rapteam::json::ReadError& e) {
    std::string what = e.what();
    if (text.find("NaN") != std::string_view::npos ||
        text.find("Infinity") != std::string_view::npos) {
      what += " (JSON has no NaN or Infinity: every number must be finite)";
    }
    throw InputError("malformed JSON: " + what);
  }
  if (!root.is_object()) {
    throw InputError(std::string("expected a JSON object at the top level, found ") +
                     type_name(root));
  }
  reject_unknown_keys(root, kTopLevelKeys, "");

  AnalysisRequest request;
  ImageGrid& grid = request.grid;
  grid.width = positive_number(required(root, "width", ""), "width");
  grid.height = positive_number(required(root, "height", ""), "height");
  if (root.contains("grid")) {
    grid.cols = grid.rows = integer_in(root["grid"], "grid", 1, kMaxGridSide);
  }
  if (root.contains("subcell")) {
    grid.subcell = integer_in(root["subcell"], "subcell", 1, kMaxSubcell);
  }
  if (const double area = grid.width * grid.height; !std::isfinite(area)) {
    throw InputError("width x height: the image area " + number_text(grid.width) + " x " +
                     number_text(grid.height) +
                     " is larger than the largest double (1.7976931348623157e308)");
  } else if (area < kMinImageArea) {
    throw InputError(
        "width x height: the image area " + number_text(grid.width) + " x " +
        number_text(grid.height) +
        " is smaller than 2^-1000 (9.33e-302), where densities per unit area overflow");
  }
  // Sigma is checked against the sides as given; everything else is then held in the frame.
  const double side = std::max(grid.width, grid.height);
  const double input_width = grid.width;
  const double input_height = grid.height;
  Frame frame{scale_exponent(grid.width), scale_exponent(grid.height), &grid};
  request.scale_x = frame.ex;
  request.scale_y = frame.ey;
  grid.width = std::ldexp(grid.width, -frame.ex);
  grid.height = std::ldexp(grid.height, -frame.ey);
  try {
    validate(grid);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }

  ConsensusOptions& c = request.consensus;
  if (root.contains("cut")) {
    const Json& cut = root["cut"];
    if (cut == "volume") {
      c.cut = Cut::volume;
    } else if (cut == "peak") {
      c.cut = Cut::peak;
    } else {
      throw InputError("cut: expected \"volume\" or \"peak\", found " + cut.dump());
    }
  }
  if (root.contains("measure")) {
    const Json& measure = root["measure"];
    if (measure == "cap") {
      c.measure = VolumeMeasure::cap;
    } else if (measure == "mass") {
      c.measure = VolumeMeasure::mass;
    } else {
      throw InputError("measure: expected \"cap\" or \"mass\", found " + measure.dump());
    }
  }
  if (root.contains("ratio")) {
    c.ratio = finite_number(root["ratio"], "ratio");
    if (!(c.ratio > 0.0 && c.ratio < 1.0)) {
      throw InputError("ratio: must be between 0 and 1 (exclusive), found " + number_text(c.ratio));
    }
  }
  if (root.contains("tolerance")) {
    c.tolerance = finite_number(root["tolerance"], "tolerance");
    if (!(c.tolerance > 0.0 && c.tolerance < 1.0)) {
      throw InputError("tolerance: must be between 0 and 1 (exclusive), found " +
                       number_text(c.tolerance));
    }
  }
  if (root.contains("connectivity")) {
    const int n = integer_in(root["connectivity"], "connectivity", 4, 8);
    if (n != 4 && n != 8) {
      throw InputError("connectivity: expected 4 or 8, found " + std::to_string(n));
    }
    c.connectivity = n == 4 ? Connectivity::four : Connectivity::eight;
  }
  if (root.contains("support_sigmas")) {
    request.kernel.support_sigmas = positive_number(root["support_sigmas"], "support_sigmas");
    if (request.kernel.support_sigmas > 64.0) {
      throw InputError("support_sigmas: at most 64");
    }
  }
  const bool has_sigma = root.contains("sigma");
  if (has_sigma) {
    request.covariance = sigma_of(root["sigma"], "sigma", side, frame);
  } else if (frame.scaled()) {
    // No vote uses the default shape, but the ensemble builds it: sigma as large as the image.
    request.covariance = frame.isotropic(side);
  } else if (!sigma_problem(1.0, side).empty()) {
    // No vote uses the default shape, but the ensemble builds it: on an image far from unit
    // size, sigma 1 is out of range, so the default is as wide as the image instead.
    request.covariance = Covariance::isotropic(side);
  }
  ShapeBudget shapes(grid, request.kernel);
  shapes.add(request.covariance, "sigma");

  const Json& votes = required(root, "votes", "");
  if (!votes.is_array()) {
    throw InputError(std::string("votes: expected an array, found ") + type_name(votes));
  }
  if (votes.empty()) {
    throw InputError("votes: the vote list is empty; a voting image needs at least one vote");
  }
  request.votes_read = votes.size();
  request.votes.reserve(votes.size());
  request.points.reserve(votes.size());
  request.voter_ids.reserve(votes.size());
  // Each voter's number, looked up as the name is read (the names stay in the JSON document
  // until parsing ends, so a voter's first name is kept by view).
  detail::VoterNumbering numbering(votes.size());
  std::vector<std::string_view> first_names;
  const auto name_of = [&first_names](std::uint32_t id) { return first_names[id]; };
  for (std::size_t i = 0; i < votes.size(); ++i) {
    const std::string where = "votes[" + std::to_string(i) + "]";
    const Json& v = votes[i];
    if (!v.is_object()) {
      throw InputError(where + ": expected an object, found " + type_name(v));
    }
    reject_unknown_keys(v, kVoteKeys, where + ": ");
    const Json& voter = required(v, "voter", where + ": ");
    if (!voter.is_string() || voter.get_ref<const std::string&>().empty()) {
      throw InputError(where + ".voter: expected a non-empty string, found " +
                       (voter.is_string() ? std::string("\"\"") : type_name(voter)));
    }
    if (const std::size_t length = voter.get_ref<const std::string&>().size();
        length > kMaxVoterNameBytes) {
      throw InputError(where + ".voter: a name of " + std::to_string(length) + " bytes; at most " +
                       std::to_string(kMaxVoterNameBytes));
    }
    Votel votel;
    votel.voter = voter.get<std::string>();
    votel.at.x = finite_number(required(v, "x", where + ": "), where + ".x");
    votel.at.y = finite_number(required(v, "y", where + ": "), where + ".y");
    votel.t = finite_number(required(v, "t", where + ": "), where + ".t");
    if (votel.at.x < 0.0 || votel.at.x > input_width) {
      throw InputError(where + ".x: " + number_text(votel.at.x) +
                       " is outside the image width [0, " + number_text(input_width) + "]");
    }
    if (votel.at.y < 0.0 || votel.at.y > input_height) {
      throw InputError(where + ".y: " + number_text(votel.at.y) +
                       " is outside the image height [0, " + number_text(input_height) + "]");
    }
    if (frame.scaled()) {
      votel.at = {std::ldexp(votel.at.x, -frame.ex), std::ldexp(votel.at.y, -frame.ey)};
    }
    if (v.contains("sigma") && v.contains("covariance")) {
      throw InputError(where + ": give either \"sigma\" or \"covariance\", not both");
    }
    if (v.contains("sigma")) {
      votel.covariance = sigma_of(v["sigma"], where + ".sigma", side, frame);
      shapes.add(*votel.covariance, where + ".sigma");
    } else if (v.contains("covariance")) {
      votel.covariance = covariance_of(v["covariance"], where + ".covariance", side, frame);
      shapes.add(*votel.covariance, where + ".covariance");
    } else if (!has_sigma) {
      throw InputError(where +
                       ": missing field \"sigma\" (give a top-level \"sigma\", or one "
                       "per vote)");
    }
    // Every votel is kept here; replace_voters() keeps each voter's latest.
    request.shaped = request.shaped || votel.covariance.has_value();
    request.points.push_back(votel.at);
    const std::string_view name = voter.get_ref<const std::string&>();
    const std::uint32_t id = numbering.number(name, name_of);
    if (id == first_names.size()) {
      first_names.push_back(name);
    }
    request.voter_ids.push_back(id);
    request.votes.push_back(std::move(votel));
  }
  return request;
}

}  // namespace

ParsedRequest parse_analysis_request(std::string_view json) {
  ParsedRequest parsed = parse_analysis_request_as_read(json);
  if (!parsed) {
    return parsed;
  }
  AnalysisRequest request = std::move(parsed).value();
  replace_voters(request);
  return request;
}

ParsedRequest parse_analysis_request_as_read(std::string_view json) {
  try {
    return parse(json);
  } catch (const InputError& e) {
    return ParsedRequest::failure(e.what());
  } catch (const Json::exception& e) {
    // Every access above is type-checked first; this is the net under that.
    return ParsedRequest::failure(std::string("invalid input: ") + e.what());
  }
}

ImageAnalysis analyze_request(const AnalysisRequest& request) {
  RequestAnalyzer analyzer;
  analyzer.analyze(request);
  return std::move(analyzer).take();
}

namespace {

// `consensus` in a frame scaled by 2^-ex along x and 2^-ey along y, written in input units (ex
// = ey = 0: as it is).
OrderedJson consensus_json(const Consensus& consensus, int ex = 0, int ey = 0) {
  const auto x = [ex](double v) { return std::ldexp(v, ex); };
  const auto y = [ey](double v) { return std::ldexp(v, ey); };
  OrderedJson out;
  out["threshold"] = std::ldexp(consensus.threshold, -(ex + ey));
  OrderedJson regions = OrderedJson::array();
  for (const Region& r : consensus.regions) {
    OrderedJson region;
    region["label"] = r.label;
    region["cells"] = r.cells;
    region["area"] = std::ldexp(r.area, ex + ey);
    region["votes"] = r.votes;
    region["density_ratio"] = r.density_ratio;
    region["bbox"] = {x(r.bbox.x0), y(r.bbox.y0), x(r.bbox.x1), y(r.bbox.y1)};
    regions.push_back(std::move(region));
  }
  out["regions"] = std::move(regions);
  out["majority"] = consensus.majority ? OrderedJson(*consensus.majority) : OrderedJson(nullptr);
  out["collaboration"] = consensus.collaboration;
  return out;
}

}  // namespace

std::string format_analysis(const AnalysisRequest& request, const ImageAnalysis& analysis,
                            double elapsed_us, int indent) {
  OrderedJson out = consensus_json(analysis.consensus, request.scale_x, request.scale_y);
  OrderedJson voters = OrderedJson::array();
  for (std::size_t i = 0; i < request.votes.size(); ++i) {
    OrderedJson voter;
    voter["voter"] = request.votes[i].voter;
    voter["in_majority"] = analysis.in_majority[i] != 0;
    voters.push_back(std::move(voter));
  }
  out["voters"] = std::move(voters);
  out["elapsed_us"] = elapsed_us;
  return out.dump(indent, ' ', false, Json::error_handler_t::replace);
}

std::string format_outcome(const ImageOutcome& outcome) {
  OrderedJson out = consensus_json(outcome.consensus);
  OrderedJson voters = OrderedJson::array();
  for (const VoterOutcome& v : outcome.voters) {
    OrderedJson voter;
    voter["voter"] = v.voter;
    voter["in_majority"] = v.in_majority;
    voters.push_back(std::move(voter));
  }
  out["voters"] = std::move(voters);
  out["duration"] = outcome.duration;
  return out.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace rapteam::sdv
