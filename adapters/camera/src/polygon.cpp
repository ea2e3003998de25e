// Polygon validation and clipping, both done by Boost.Geometry.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#include <fmt/format.h>

#include <rapteam/camera/geometry.hpp>

namespace rapteam::camera {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
// Counter-clockwise and closed, to match Polygon's own convention.
using BgPolygon = bg::model::polygon<BgPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BgBox = bg::model::box<BgPoint>;
using BgSegment = bg::model::segment<BgPoint>;

std::string point_text(const Point& p) {
  return fmt::format("({}, {})", p.x, p.y);
}

// Boost says *that* a ring intersects itself; a person fixing the input wants to know *where*.
// Quadratic, so only for polygons of a size people write by hand.
std::optional<std::string> find_crossing(const std::vector<Point>& v) {
  const std::size_t n = v.size();
  if (n > 256) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const BgSegment a{{v[i].x, v[i].y}, {v[(i + 1) % n].x, v[(i + 1) % n].y}};
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) {
        continue;  // neighbours through the closing vertex
      }
      const BgSegment b{{v[j].x, v[j].y}, {v[(j + 1) % n].x, v[(j + 1) % n].y}};
      if (bg::intersects(a, b)) {
        return fmt::format("edge {}->{} crosses edge {}->{}", point_text(v[i]),
                           point_text(v[(i + 1) % n]), point_text(v[j]),
                           point_text(v[(j + 1) % n]));
      }
    }
  }
  return std::nullopt;
}

}  // namespace

Checked<Polygon> Polygon::make(std::vector<Point> vertices) {
  if (vertices.size() > kMaxPolygonVertices) {
    return Checked<Polygon>::failure(
        fmt::format("polygon has {} vertices, more than the limit of {}", vertices.size(),
                    kMaxPolygonVertices));
  }
  for (const Point& p : vertices) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      return Checked<Polygon>::failure(
          fmt::format("polygon has a non-finite coordinate {}", point_text(p)));
    }
    // Far beyond any panorama, and where products of coordinates would start to overflow.
    if (std::abs(p.x) > kMaxCoordinate || std::abs(p.y) > kMaxCoordinate) {
      return Checked<Polygon>::failure(
          fmt::format("polygon vertex {} is beyond +-{:g}, the largest coordinate supported",
                      point_text(p), kMaxCoordinate));
    }
  }
  // Repeated consecutive vertices (and an explicit closing vertex) carry no shape; drop them so
  // that the remaining checks see the polygon the person meant.
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  while (vertices.size() > 1 && vertices.front() == vertices.back()) {
    vertices.pop_back();
  }
  if (vertices.size() < 3) {
    return Checked<Polygon>::failure(
        fmt::format("polygon needs at least 3 distinct vertices, it has {}", vertices.size()));
  }

  Box bounds{vertices[0].x, vertices[0].y, vertices[0].x, vertices[0].y};
  for (const Point& p : vertices) {
    bounds.xmin = std::min(bounds.xmin, p.x);
    bounds.ymin = std::min(bounds.ymin, p.y);
    bounds.xmax = std::max(bounds.xmax, p.x);
    bounds.ymax = std::max(bounds.ymax, p.y);
  }
  // Shoelace area; its sign is the orientation.
  double twice_area = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Point& a = vertices[i];
    const Point& b = vertices[(i + 1) % vertices.size()];
    twice_area +=
        (a.x - bounds.xmin) * (b.y - bounds.ymin) - (b.x - bounds.xmin) * (a.y - bounds.ymin);
  }
  if (twice_area < 0) {
    std::reverse(vertices.begin(), vertices.end());
  }

  const double side = std::max(bounds.width(), bounds.height());
  const bool flat = !(std::abs(twice_area) / 2 > 1e-12 * side * side);
  if (flat) {
    // A bow-tie's lobes cancel in the shoelace sum; telling its author "zero area" would send
    // them looking for the wrong mistake. (Boost's verdict on flat rings is not about that.)
    if (auto crossing = find_crossing(vertices)) {
      return Checked<Polygon>::failure("polygon is self-intersecting: " + *crossing);
    }
    return Checked<Polygon>::failure("polygon has zero area (its vertices lie on one line)");
  }

  BgPolygon shape;
  for (const Point& p : vertices) {
    bg::append(shape.outer(), BgPoint{p.x, p.y});
  }
  bg::append(shape.outer(), BgPoint{vertices[0].x, vertices[0].y});
  bg::validity_failure_type failure = bg::no_failure;
  if (!bg::is_valid(shape, failure)) {
    if (failure == bg::failure_self_intersections) {
      return Checked<Polygon>::failure("polygon is self-intersecting: " +
                                       find_crossing(vertices).value_or("two of its edges cross"));
    }
    if (failure == bg::failure_spikes) {
      return Checked<Polygon>::failure(
          "polygon is self-intersecting: an edge folds back along its neighbour (a spike)");
    }
    return Checked<Polygon>::failure(
        fmt::format("polygon is not a simple polygon (Boost.Geometry validity failure {})",
                    static_cast<int>(failure)));
  }
  const double area = std::abs(twice_area) / 2;
  return Polygon(std::move(vertices), area, bounds);
}

Polygon Polygon::rectangle(const Box& box) {
  if (!(std::isfinite(box.xmin) && std::isfinite(box.xmax) && std::isfinite(box.ymin) &&
        std::isfinite(box.ymax) && box.xmax > box.xmin && box.ymax > box.ymin &&
        std::max({std::abs(box.xmin), std::abs(box.xmax), std::abs(box.ymin),
                  std::abs(box.ymax)}) <= kMaxCoordinate)) {
    throw InputError("rectangle needs finite bounds within +-1e15 and positive width and height");
  }
  return Polygon(
      {{box.xmin, box.ymin}, {box.xmax, box.ymin}, {box.xmax, box.ymax}, {box.xmin, box.ymax}},
      box.area(), box);
}

double intersection_area(const Polygon& polygon, const Box& box) {
  const Box& b = polygon.bounds();
  if (!b.intersects(box)) {
    return 0;
  }
  if (box.contains(b)) {
    return polygon.area();
  }
  BgPolygon shape;
  for (const Point& p : polygon.vertices()) {
    bg::append(shape.outer(), BgPoint{p.x, p.y});
  }
  bg::append(shape.outer(), BgPoint{polygon.vertices()[0].x, polygon.vertices()[0].y});
  const BgBox clip{{box.xmin, box.ymin}, {box.xmax, box.ymax}};
  std::vector<BgPolygon> pieces;
  bg::intersection(shape, clip, pieces);
  double area = 0;
  for (const BgPolygon& piece : pieces) {
    area += bg::area(piece);
  }
  return std::abs(area);
}

}  // namespace rapteam::camera
