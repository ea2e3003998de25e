#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "rapteam/rescue/svg.hpp"
#include "svg_writer.hpp"

namespace rapteam::rescue {
namespace {

// A "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `ticks` intervals.
double nice_step(double range, int ticks) {
  if (!(range > 0.0)) {
    return 1.0;
  }
  const double raw = range / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / power;
  return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * power;
}

struct Panel {
  double left;
  double top;
  double width;
  double height;
  double x_max;
  double y_max;
};

void draw_panel(std::ostream& out, const Panel& p, std::string_view label, std::string_view colour,
                std::span<const ScoreSample> history,
                const std::function<double(const ScoreSample&)>& value) {
  const auto sx = [&](double x) { return p.left + x / p.x_max * p.width; };
  const auto sy = [&](double y) { return p.top + p.height - y / p.y_max * p.height; };
  out << "<rect x=\"" << svg::num(p.left) << "\" y=\"" << svg::num(p.top) << "\" width=\""
      << svg::num(p.width) << "\" height=\"" << svg::num(p.height)
      << "\" fill=\"#fafafa\" stroke=\"#888888\"/>\n";
  const double ystep = nice_step(p.y_max, 5);
  for (double y = 0.0; y <= p.y_max + 1e-9; y += ystep) {
    out << "<line x1=\"" << svg::num(p.left) << "\" x2=\"" << svg::num(p.left + p.width)
        << "\" y1=\"" << svg::num(sy(y)) << "\" y2=\"" << svg::num(sy(y))
        << "\" stroke=\"#dddddd\"/><text x=\"" << svg::num(p.left - 6) << "\" y=\""
        << svg::num(sy(y) + 4) << "\" font-size=\"11\" text-anchor=\"end\">" << svg::num(y, 2)
        << "</text>\n";
  }
  const double xstep = std::max(1.0, nice_step(p.x_max, 10));
  for (double x = 0.0; x <= p.x_max + 1e-9; x += xstep) {
    out << "<line x1=\"" << svg::num(sx(x)) << "\" x2=\"" << svg::num(sx(x)) << "\" y1=\""
        << svg::num(p.top + p.height) << "\" y2=\"" << svg::num(p.top + p.height + 4)
        << "\" stroke=\"#888888\"/><text x=\"" << svg::num(sx(x)) << "\" y=\""
        << svg::num(p.top + p.height + 16) << "\" font-size=\"11\" text-anchor=\"middle\">"
        << svg::num(x, 0) << "</text>\n";
  }
  out << "<text x=\"" << svg::num(p.left) << "\" y=\"" << svg::num(p.top - 6)
      << "\" font-size=\"12\" font-weight=\"bold\">" << svg::xml_escape(label) << "</text>\n";
  if (history.empty()) {
    return;
  }
  out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"";
  for (const ScoreSample& s : history) {
    out << svg::num(sx(s.step)) << ',' << svg::num(sy(value(s))) << ' ';
  }
  out << "\"/>\n";
}

}  // namespace

void write_score_plot_svg(std::ostream& out, std::span<const ScoreSample> history,
                          const ScorePlotOptions& options) {
  const double w = options.width_px;
  const double h = options.height_px;
  svg::begin_document(out, w, h);
  out << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out << "<text x=\"" << svg::num(w / 2) << "\" y=\"22\" font-size=\"15\" font-weight=\"bold\" "
      << "text-anchor=\"middle\">" << svg::xml_escape(options.title) << "</text>\n";

  double x_max = 1.0;
  double destroyed_max = 0.0;
  double score_max = 0.0;
  for (const ScoreSample& s : history) {
    x_max = std::max(x_max, static_cast<double>(s.step));
    destroyed_max = std::max(destroyed_max, 100.0 * s.destroyed_share);
    score_max = std::max(score_max, s.robocup_score);
  }
  // Round the axes up to a tick so that the lines never touch the frame.
  const auto round_up = [](double v, double floor_value) {
    const double m = std::max(v, floor_value);
    const double step = nice_step(m, 5);
    return std::ceil(m / step * (1.0 + 1e-12)) * step;
  };
  const double left = 64;
  const double right = 20;
  const double gap = 56;
  const double top = 56;
  const double panel_h = (h - top - gap - 40) / 2;
  draw_panel(out, Panel{left, top, w - left - right, panel_h, x_max, round_up(destroyed_max, 1.0)},
             "Share of the city destroyed by fire (%)", "#d01010", history,
             [](const ScoreSample& s) { return 100.0 * s.destroyed_share; });
  draw_panel(
      out,
      Panel{left, top + panel_h + gap, w - left - right, panel_h, x_max, round_up(score_max, 1.0)},
      "RoboCup Rescue score: (civilians alive + health) x sqrt(building score)", "#1f5fe0", history,
      [](const ScoreSample& s) { return s.robocup_score; });
  out << "<text x=\"" << svg::num(left + (w - left - right) / 2) << "\" y=\"" << svg::num(h - 8)
      << "\" font-size=\"12\" text-anchor=\"middle\">step</text>\n";
  svg::end_document(out);
}

}  // namespace rapteam::rescue
