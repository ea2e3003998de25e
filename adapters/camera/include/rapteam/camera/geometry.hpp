// Plane geometry of the frame-selection problem (seed 002, section III): points, axis-aligned boxes
// and the simple polygons that requests are made of. Coordinates are panorama units, x to the
// right (pan) and y along tilt.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <rapteam/camera/checked.hpp>

namespace rapteam::camera {

struct Point {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point&, const Point&) = default;
};

/// A closed axis-aligned box [xmin, xmax] x [ymin, ymax].
struct Box {
  double xmin = 0;
  double ymin = 0;
  double xmax = 0;
  double ymax = 0;

  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
  double area() const { return width() * height(); }
  /// True when the two boxes share at least one point.
  bool intersects(const Box& other) const {
    return xmin <= other.xmax && other.xmin <= xmax && ymin <= other.ymax && other.ymin <= ymax;
  }
  /// True when `inner` lies inside this box (boundaries may touch).
  bool contains(const Box& inner) const {
    return xmin <= inner.xmin && inner.xmax <= xmax && ymin <= inner.ymin && inner.ymax <= ymax;
  }
  friend bool operator==(const Box&, const Box&) = default;
};

/// The largest coordinate magnitude polygons and cameras may use.
inline constexpr double kMaxCoordinate = 1e15;
/// Most vertices a polygon may have: validating one costs O(n log n) with a large constant, and
/// a request is a region someone outlines, not a survey (docs/frame-selection.md, "Memory
/// budget").
inline constexpr std::size_t kMaxPolygonVertices = 65536;

/// A simple polygon with positive area: at least three distinct vertices, finite coordinates, no
/// two edges crossing or touching except neighbours at their shared vertex. Immutable once made;
/// the only way to get one is through make() (or rectangle()), which checks all of that.
class Polygon {
 public:
  /// Validates `vertices` (either orientation; a last vertex equal to the first is dropped, and so
  /// are repeated consecutive vertices) and stores them counter-clockwise (y up). Fails, with a
  /// message that says what is wrong, for fewer than three distinct vertices or more than
  /// kMaxPolygonVertices, a non-finite
  /// coordinate or one beyond kMaxCoordinate, an edge crossing another or folding back on its
  /// neighbour, or zero area (below 1e-12 of the square of the larger bounding-box side).
  static Checked<Polygon> make(std::vector<Point> vertices);
  /// The rectangle `box`; throws InputError unless it has positive, finite width and height.
  static Polygon rectangle(const Box& box);

  /// Counter-clockwise, without a repeated closing vertex.
  const std::vector<Point>& vertices() const { return vertices_; }
  /// The enclosed area (> 0).
  double area() const { return area_; }
  const Box& bounds() const { return bounds_; }

 private:
  Polygon(std::vector<Point> vertices, double area, Box bounds)
      : vertices_(std::move(vertices)), area_(area), bounds_(bounds) {}

  std::vector<Point> vertices_;
  double area_;
  Box bounds_;
};

/// Area of the part of `polygon` inside `box` (exact up to rounding; Boost.Geometry clipping).
double intersection_area(const Polygon& polygon, const Box& box);

}  // namespace rapteam::camera
