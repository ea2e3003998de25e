// JSON parsing with nlohmann-json; every check names the JSON path of what it rejects.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/camera/frame_json.hpp>
#include <rapteam/core/did_you_mean.hpp>
#include <rapteam/core/json.hpp>

namespace rapteam::camera {
namespace {

using nlohmann::json;

// Thrown inside the parser only; turned into a Checked failure at the boundary.
struct BadField {
  std::string message;
};

std::string type_name(const json& v) {
  if (v.is_number()) {
    return "a number";
  }
  if (v.is_string()) {
    return "a string";
  }
  if (v.is_boolean()) {
    return "a boolean";
  }
  if (v.is_null()) {
    return "null";
  }
  if (v.is_array()) {
    return "an array";
  }
  return "an object";
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw BadField{path.empty() ? what : path + ": " + what};
}

double number(const json& v, const std::string& path) {
  if (!v.is_number()) {
    fail(path, "expected a number, got " + type_name(v));
  }
  const double x = v.get<double>();
  if (!std::isfinite(x)) {
    fail(path, "expected a finite number");
  }
  return x;
}

void reject_unknown(const json& object, const std::string& path,
                    const std::vector<std::string>& known) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) {
      continue;
    }
    std::string message = fmt::format("unknown field \"{}\"", key);
    if (const auto nearest = rapteam::did_you_mean(key, known)) {
      message += fmt::format("; did you mean \"{}\"?", *nearest);
    } else {
      message += "; expected one of:";
      for (const std::string& k : known) {
        message += " " + k;
      }
    }
    fail(path, message);
  }
}

const json& field(const json& object, const std::string& path, const char* name) {
  const auto it = object.find(name);
  if (it == object.end()) {
    fail(path, fmt::format("missing field \"{}\"", name));
  }
  return *it;
}

std::string child(const std::string& path, const char* name) {
  return path.empty() ? name : path + "." + name;
}

Polygon parse_polygon(const json& v, const std::string& path) {
  if (!v.is_array()) {
    fail(path, "expected an array of points [[x, y], ...], got " + type_name(v));
  }
  if (v.size() > kMaxPolygonVertices) {  // before reading them all
    fail(path, fmt::format("polygon has {} vertices, more than the limit of {}", v.size(),
                           kMaxPolygonVertices));
  }
  std::vector<Point> points;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string at = fmt::format("{}[{}]", path, i);
    const json& p = v[i];
    if (!p.is_array() || p.size() != 2) {
      fail(at, "expected a point [x, y], got " +
                   (p.is_array() ? fmt::format("an array of {} values", p.size()) : type_name(p)));
    }
    points.push_back({number(p[0], at + "[0]"), number(p[1], at + "[1]")});
  }
  if (points.size() < 3) {
    fail(path, fmt::format("a polygon needs at least 3 points, got {}", points.size()));
  }
  auto polygon = Polygon::make(std::move(points));
  if (!polygon) {
    fail(path, polygon.error());
  }
  return std::move(polygon).value();
}

FrameQuery parse_query(const json& doc) {
  if (!doc.is_object()) {
    fail("", "expected a JSON object at the top level, got " + type_name(doc));
  }
  reject_unknown(doc, "", {"w", "h", "zmin", "zmax", "kx", "ky", "eps", "algorithm", "requests"});
  FrameQuery q;
  Camera& c = q.problem.camera;
  c.w = number(field(doc, "", "w"), "w");
  c.h = number(field(doc, "", "h"), "h");
  c.zmin = number(field(doc, "", "zmin"), "zmin");
  c.zmax = number(field(doc, "", "zmax"), "zmax");
  if (doc.contains("kx")) {
    c.kx = number(doc["kx"], "kx");
  }
  if (doc.contains("ky")) {
    c.ky = number(doc["ky"], "ky");
  }
  if (c.w < 0) {
    fail("w", fmt::format("pan range must be >= 0, got {}", c.w));
  }
  if (c.h < 0) {
    fail("h", fmt::format("tilt range must be >= 0, got {}", c.h));
  }
  if (c.zmin <= 0) {
    fail("zmin", fmt::format("must be > 0 (a camera has finite resolution), got {}", c.zmin));
  }
  if (c.zmin > c.zmax) {
    fail("zmax", fmt::format("must be >= zmin ({}), got {}", c.zmin, c.zmax));
  }
  if (c.kx <= 0) {
    fail("kx", fmt::format("aspect ratio must be > 0, got {}", c.kx));
  }
  if (c.ky <= 0) {
    fail("ky", fmt::format("aspect ratio must be > 0, got {}", c.ky));
  }
  if (auto problem = check_camera(c)) {
    fail("", *problem);
  }
  if (doc.contains("eps")) {
    q.options.epsilon = number(doc["eps"], "eps");
  }
  if (!(q.options.epsilon > 0 && q.options.epsilon < 1)) {
    fail("eps", fmt::format("approximation bound must be in (0, 1), got {}", q.options.epsilon));
  }
  if (doc.contains("algorithm")) {
    const json& a = doc["algorithm"];
    if (!a.is_string()) {
      fail("algorithm", "expected \"bnb\" or \"lattice\", got " + type_name(a));
    }
    const auto name = a.get<std::string>();
    if (name == "bnb") {
      q.options.algorithm = Algorithm::branch_and_bound;
    } else if (name == "lattice") {
      q.options.algorithm = Algorithm::exhaustive_lattice;
    } else {
      fail("algorithm", fmt::format("expected \"bnb\" or \"lattice\", got \"{}\"", name));
    }
  }
  const json& requests = field(doc, "", "requests");
  if (!requests.is_array()) {
    fail("requests", "expected an array of requests, got " + type_name(requests));
  }
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const std::string at = fmt::format("requests[{}]", i);
    const json& r = requests[i];
    if (!r.is_object()) {
      fail(at, "expected an object {\"polygon\": [...], \"z\": ...}, got " + type_name(r));
    }
    reject_unknown(r, at, {"polygon", "z"});
    Polygon polygon = parse_polygon(field(r, at, "polygon"), child(at, "polygon"));
    const double z = number(field(r, at, "z"), child(at, "z"));
    if (z <= 0) {
      fail(child(at, "z"), fmt::format("resolution must be > 0, got {}", z));
    }
    q.problem.requests.push_back(Request{std::move(polygon), z});
  }
  return q;
}

// nlohmann's messages start with "[json.exception.parse_error.101] "; people need what follows.
std::string without_prefix(const std::string& what) {
  const auto end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                            : what;
}

}  // namespace

Checked<FrameQuery> parse_frame_query(std::string_view text) {
  if (text.size() > kMaxQueryBytes) {
    return Checked<FrameQuery>::failure(
        fmt::format("the problem is {} bytes, more than the limit of {} MiB", text.size(),
                    kMaxQueryBytes >> 20));
  }
  json doc;
  try {
    doc = rapteam::json::read(text);
  } catch (const rapteam::json::ReadError& e) {
    return Checked<FrameQuery>::failure(std::string("invalid JSON: ") + e.what());
  }
  try {
    return parse_query(doc);
  } catch (const BadField& e) {
    return Checked<FrameQuery>::failure(e.message);
  } catch (const json::exception& e) {
    return Checked<FrameQuery>::failure("invalid input: " + without_prefix(e.what()));
  }
}

std::string format_frame_answer(const SearchResult& r, std::uint64_t elapsed_us) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();  // fields in documented order
  out["frame"] = {r.frame.x, r.frame.y, r.frame.z};
  out["satisfaction"] = r.satisfaction;
  out["evaluated"] = r.evaluated;
  out["lattice_points"] = r.lattice_points;
  out["elapsed_us"] = elapsed_us;
  return out.dump();
}

std::string polygon_to_json(const Polygon& polygon) {
  json out = json::array();
  for (const Point& p : polygon.vertices()) {
    out.push_back({p.x, p.y});
  }
  return out.dump();
}

Checked<Polygon> polygon_from_json(std::string_view text) {
  try {
    return parse_polygon(rapteam::json::read(text), "polygon");
  } catch (const rapteam::json::ReadError& e) {
    return Checked<Polygon>::failure(std::string("invalid JSON: ") + e.what());
  } catch (const json::exception& e) {
    return Checked<Polygon>::failure("invalid JSON: " + without_prefix(e.what()));
  } catch (const BadField& e) {
    return Checked<Polygon>::failure(e.message);
  }
}

}  // namespace rapteam::camera
