// The experiment chart: one bar per configuration (brigades x maxAsked) with a standard-deviation
// whisker, in two panels: Table 1's destroyed share and Table 2's fire chief roles.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <rapteam/rescue_team/experiment.hpp>

namespace rapteam::rescue_team {

namespace {

std::string number(double v) {
  return fmt::format("{:.1f}", v);
}

// The axis of a panel: from 0 to `top` in steps of `step`, a round number (1, 2, 2.5 or 5 times a
// power of ten) chosen so that about four steps reach the largest whisker.
struct Axis {
  double step = 1.0;
  double top = 4.0;
};

Axis round_axis(double max) {
  const double rough = max / 4.0;
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  double step = 10.0 * power;
  for (const double m : {1.0, 2.0, 2.5, 5.0}) {
    if (m * power >= rough) {
      step = m * power;
      break;
    }
  }
  return {step, step * std::ceil(max / step - 1e-9)};
}

void panel(std::string& out, double top, double height, double width, const std::string& title,
           const std::vector<ConfigurationRow>& rows, Stat ConfigurationRow::*value) {
  const double left = 70.0;
  const double bottom = top + height;
  double largest = 0.0;
  for (const auto& r : rows) {
    largest = std::max(largest, (r.*value).mean + (r.*value).sd);
  }
  const Axis axis = round_axis(largest > 0.0 ? largest : 1.0);
  const double max = axis.top;
  // The title sits above the space a mean's label may take over the highest whisker.
  out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
                     left, number(top - 24), title);
  out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#333\"/>\n", left,
                     number(top), number(bottom));
  out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#333\"/>\n", left,
                     number(bottom), number(width - 20));
  const int ticks = static_cast<int>(std::lround(axis.top / axis.step));
  for (int t = 0; t <= ticks; ++t) {
    const double v = axis.step * t;
    const double y = bottom - height * v / max;
    out += fmt::format(
        "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\">{}</text>\n"
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#ddd\"/>\n",
        left - 6, number(y + 4), fmt::format("{:g}", v), left, number(y), number(width - 20),
        number(y));
  }
  const double slot = (width - left - 30.0) / std::max<std::size_t>(1, rows.size());
  static constexpr const char* colours[] = {"#c0392b", "#e67e22", "#2980b9"};
  std::vector<std::string> max_asked;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    auto it = std::find(max_asked.begin(), max_asked.end(), r.max_asked);
    if (it == max_asked.end()) {
      max_asked.push_back(r.max_asked);
      it = max_asked.end() - 1;
    }
    const char* colour = colours[static_cast<std::size_t>(it - max_asked.begin()) % 3];
    const Stat& s = r.*value;
    const double x = left + 10.0 + slot * static_cast<double>(i);
    const double w = slot * 0.7;
    const double h = height * s.mean / max;
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
                       number(x), number(bottom - h), number(w), number(h), colour);
    const double y_hi = bottom - height * (s.mean + s.sd) / max;
    const double y_lo = bottom - height * std::max(0.0, s.mean - s.sd) / max;
    const double cx = x + w / 2;
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#000\"/>\n"
        "<line x1=\"{3}\" y1=\"{1}\" x2=\"{4}\" y2=\"{1}\" stroke=\"#000\"/>\n"
        "<line x1=\"{3}\" y1=\"{2}\" x2=\"{4}\" y2=\"{2}\" stroke=\"#000\"/>\n",
        number(cx), number(y_hi), number(y_lo), number(cx - 5), number(cx + 5));
    // The mean's label goes above the whisker, never across it.
    out += fmt::format(
        "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{}</text>\n"
        "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{} brig., {}</text>\n",
        number(cx), number(y_hi - 5), fmt::format("{:.3g}", s.mean), number(cx),
        number(bottom + 16), r.brigades, r.max_asked);
  }
}

}  // namespace

std::string experiment_svg(const ExperimentResult& result) {
  const double width = 900.0;
  const double height = 620.0;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" font-family=\"sans-serif\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"20\" y=\"26\" font-size=\"15\" font-weight=\"bold\">Seed 003 experiment: asking "
      "the fire chief early (maxAsked 0%) or late (100%), or never (infinite)</text>\n",
      width, height);
  panel(out, 70.0, 200.0, width, "Table 1: share of the city destroyed, % (mean, sd bars)",
        result.configurations, &ConfigurationRow::destroyed_percent);
  panel(out, 360.0, 200.0, width, "Table 2: role-allocation roles the fire chief took",
        result.configurations, &ConfigurationRow::chief_roles);
  out += "</svg>\n";
  return out;
}

}  // namespace rapteam::rescue_team
