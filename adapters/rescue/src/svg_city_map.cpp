#include <algorithm>
#include <array>
#include <sstream>

#include "rapteam/rescue/svg.hpp"
#include "svg_writer.hpp"

namespace rapteam::rescue {
namespace {

// Close to the RoboCup Rescue viewer: greys for intact, yellow to red for fire, blue for water,
// greens for damage after the fire, black for burnt out.
constexpr std::array<std::string_view, kFireStateCount> kStateColour = {
    "#b4b4b4", "#ffd21f", "#ff8c00", "#d01010", "#6495ed",
    "#9cc59c", "#6e9f6e", "#3f6440", "#202020"};
constexpr std::string_view kRefugeColour = "#2fa86a";
// Fire brigades are drawn in cyan, a hue no building state uses: red would read as a building in
// inferno (or a burning one), the very thing a brigade is sent to.
constexpr std::string_view kBrigadeColour = "#00c8e6";
constexpr std::string_view kCameraColour = "#d000d0";
constexpr std::string_view kStreetColour = "#f2f2f2";
constexpr std::string_view kBlockColour = "#e1e1dc";

constexpr double kHeader = 44.0;
constexpr double kLegend = 64.0;

std::string_view civilian_colour(const Civilian& c) {
  if (!c.alive()) {
    return "#000000";
  }
  if (c.rescued) {
    return "#22c322";
  }
  return c.found ? "#ff4fa3" : "#7b2fd0";
}

}  // namespace

void write_city_map_svg(std::ostream& out, const Simulation& sim, const CityMapOptions& options) {
  const City& city = sim.city();
  const double scale = options.width_px / city.width_m();
  const double map_h = city.height_m() * scale;
  const double legend_h = options.show_legend ? kLegend : 0.0;
  const double width = options.width_px;
  const double height = kHeader + map_h + legend_h;
  // City y grows north, SVG y grows down.
  const auto px = [&](double x) { return svg::num(x * scale); };
  const auto py = [&](double y) { return svg::num(kHeader + (city.height_m() - y) * scale); };
  const auto len = [&](double metres) { return svg::num(metres * scale); };

  svg::begin_document(out, width, height);
  out << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";

  const ScoreSample& s = sim.score();
  std::string title = options.title;
  if (title.empty()) {
    title = sim.scenario().name + ", step " + std::to_string(sim.steps_done());
  }
  out << "<text x=\"8\" y=\"18\" font-size=\"15\" font-weight=\"bold\">" << svg::xml_escape(title)
      << "</text>\n";
  out << "<text x=\"8\" y=\"36\" font-size=\"12\">destroyed by fire "
      << svg::num(100.0 * s.destroyed_share, 1) << "%, RoboCup Rescue score "
      << svg::num(s.robocup_score, 2) << ", buildings on fire " << s.buildings_on_fire
      << ", civilians alive " << s.civilians_alive << "/" << s.civilians << " (rescued "
      << s.civilians_rescued << ")</text>\n";

  // Streets are the background; blocks are drawn on top of it.
  out << "<rect x=\"0\" y=\"" << svg::num(kHeader) << "\" width=\"" << svg::num(width)
      << "\" height=\"" << svg::num(map_h) << "\" fill=\"" << kStreetColour << "\"/>\n";
  const CityParams& c = city.params();
  if (options.show_streets) {
    out << "<g fill=\"" << kBlockColour << "\">\n";
    const double half = c.street_width_m / 2;
    for (int by = 0; by < c.blocks_y; ++by) {
      for (int bx = 0; bx < c.blocks_x; ++bx) {
        out << "<rect x=\"" << px(bx * c.block_pitch_m + half) << "\" y=\""
            << py((by + 1) * c.block_pitch_m - half) << "\" width=\""
            << len(c.block_pitch_m - c.street_width_m) << "\" height=\""
            << len(c.block_pitch_m - c.street_width_m) << "\"/>\n";
      }
    }
    out << "</g>\n";
  }

  // Buildings, grouped by colour to keep the file small.
  for (int state = -1; state < kFireStateCount; ++state) {
    const std::string_view colour =
        state < 0 ? kRefugeColour : kStateColour[static_cast<std::size_t>(state)];
    std::ostringstream group;
    for (const Building& b : city.buildings()) {
      const bool match =
          state < 0 ? b.refuge : !b.refuge && static_cast<int>(sim.fire_state(b.id)) == state;
      if (!match) {
        continue;
      }
      group << "<rect x=\"" << px(b.centre.x - b.side_m / 2) << "\" y=\""
            << py(b.centre.y + b.side_m / 2) << "\" width=\"" << len(b.side_m) << "\" height=\""
            << len(b.side_m) << "\"/>\n";
    }
    const std::string rects = group.str();
    if (!rects.empty()) {
      out << "<g fill=\"" << colour << "\"" << (state < 0 ? " stroke=\"#0b5d33\"" : "") << ">\n"
          << rects << "</g>\n";
    }
  }

  const double mark = std::max(7.0, 8.0 * scale);
  if (options.show_civilians) {
    out << "<g stroke=\"#ffffff\" stroke-width=\"0.5\">\n";
    std::vector<int> in_building(static_cast<std::size_t>(city.building_count()), 0);
    for (const Civilian& civ : sim.civilians()) {
      const Building& b = city.building(civ.building);
      // Civilians of one building sit on a small grid inside it.
      const int k = in_building[static_cast<std::size_t>(civ.building)]++;
      const double step = b.side_m / 4;
      const double x = b.centre.x - b.side_m / 2 + step * (0.5 + (k % 4));
      const double y = b.centre.y + b.side_m / 2 - step * (0.5 + ((k / 4) % 4));
      out << "<circle cx=\"" << px(x) << "\" cy=\"" << py(y) << "\" r=\"" << svg::num(mark * 0.3)
          << "\" fill=\"" << civilian_colour(civ) << "\"/>\n";
    }
    out << "</g>\n";
  }

  if (options.show_units) {
    out << "<g stroke=\"#000000\" stroke-width=\"1\">\n";
    for (const Unit& u : sim.units()) {
      const Point p = sim.position(u.id);
      const std::string x = px(p.x);
      const std::string y = py(p.y);
      const std::string_view broken = u.broken ? " fill-opacity=\"0.35\"" : "";
      out << "<g><title>" << svg::xml_escape(u.name) << ": " << to_string(u.activity) << "</title>";
      switch (u.kind) {
        case UnitKind::FireBrigade:
          out << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << svg::num(mark * 0.6)
              << "\" fill=\"" << kBrigadeColour << "\"" << broken << "/>";
          break;
        case UnitKind::SearchRobot:
          out << "<rect x=\"" << svg::num(p.x * scale - mark * 0.55) << "\" y=\""
              << svg::num(kHeader + (city.height_m() - p.y) * scale - mark * 0.55) << "\" width=\""
              << svg::num(mark * 1.1) << "\" height=\"" << svg::num(mark * 1.1)
              << "\" fill=\"#1f5fe0\"" << broken << "/>";
          break;
        case UnitKind::Paramedic: {
          const double a = mark * 0.7;
          const double t = mark * 0.25;
          const double cx = p.x * scale;
          const double cy = kHeader + (city.height_m() - p.y) * scale;
          out << "<path d=\"M" << svg::num(cx - t) << ' ' << svg::num(cy - a) << "h"
              << svg::num(2 * t) << "v" << svg::num(a - t) << "h" << svg::num(a - t) << "v"
              << svg::num(2 * t) << "h" << svg::num(t - a) << "v" << svg::num(a - t) << "h"
              << svg::num(-2 * t) << "v" << svg::num(t - a) << "h" << svg::num(t - a) << "v"
              << svg::num(-2 * t) << "h" << svg::num(a - t) << "z\" fill=\"#ffffff\"" << broken
              << "/>";
          break;
        }
      }
      out << "</g>\n";
    }
    out << "</g>\n";
  }

  if (options.camera_frame) {
    // What the camera sees now, clipped to the city (a frame may reach past its edge).
    const CityRect& f = *options.camera_frame;
    const double x0 = std::clamp(f.xmin, 0.0, city.width_m());
    const double x1 = std::clamp(f.xmax, 0.0, city.width_m());
    const double y0 = std::clamp(f.ymin, 0.0, city.height_m());
    const double y1 = std::clamp(f.ymax, 0.0, city.height_m());
    out << "<rect id=\"camera-frame\" x=\"" << px(x0) << "\" y=\"" << py(y1) << "\" width=\""
        << len(x1 - x0) << "\" height=\"" << len(y1 - y0) << "\" fill=\"none\" stroke=\""
        << kCameraColour << "\" stroke-width=\"2\" stroke-dasharray=\"6 3\"><title>the camera's "
        << "frame</title></rect>\n";
  }

  if (options.show_legend) {
    const double top = kHeader + map_h + 10;
    double x = 8;
    const auto swatch = [&](std::string_view colour, std::string_view label, double y) {
      out << "<rect x=\"" << svg::num(x) << "\" y=\"" << svg::num(y) << "\" width=\"10\" "
          << "height=\"10\" fill=\"" << colour << "\" stroke=\"#555555\" stroke-width=\"0.5\"/>"
          << "<text x=\"" << svg::num(x + 14) << "\" y=\"" << svg::num(y + 9)
          << "\" font-size=\"11\">" << svg::xml_escape(label) << "</text>\n";
      x += 16 + 6.5 * static_cast<double>(label.size()) + 10;
    };
    for (int state = 0; state < kFireStateCount; ++state) {
      swatch(kStateColour[static_cast<std::size_t>(state)],
             to_string(static_cast<FireState>(state)), top);
    }
    swatch(kRefugeColour, "refuge", top);
    x = 8;
    swatch(kBrigadeColour, "fire brigade", top + 22);
    swatch("#1f5fe0", "search robot", top + 22);
    swatch("#ffffff", "paramedic", top + 22);
    swatch("#7b2fd0", "trapped civilian", top + 22);
    swatch("#ff4fa3", "found", top + 22);
    swatch("#22c322", "rescued", top + 22);
    swatch("#000000", "dead", top + 22);
    if (options.camera_frame) {
      swatch(kCameraColour, "camera's frame", top + 22);
    }
  }
  svg::end_document(out);
}

}  // namespace rapteam::rescue
