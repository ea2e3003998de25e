#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>

#include <rapteam/core/xml_escape.hpp>
#include <rapteam/sdv/svg.hpp>

namespace rapteam::sdv {

namespace {

constexpr int kLevels = 48;
constexpr std::size_t kMaxVotelsDrawn = 2000;

// A perceptually ordered dark-to-bright ramp (close to matplotlib's "inferno"), interpolated.
std::string heat_colour(int level) {
  static constexpr std::array<std::array<double, 3>, 6> anchors = {
      {{0, 0, 4}, {40, 11, 84}, {101, 21, 110}, {187, 55, 84}, {249, 142, 9}, {252, 255, 164}}};
  const double u = static_cast<double>(level) / (kLevels - 1) * (anchors.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(u), anchors.size() - 2);
  const double f = u - static_cast<double>(i);
  char out[8];
  std::snprintf(out, sizeof out, "#%02x%02x%02x",
                static_cast<int>(anchors[i][0] + f * (anchors[i + 1][0] - anchors[i][0])),
                static_cast<int>(anchors[i][1] + f * (anchors[i + 1][1] - anchors[i][1])),
                static_cast<int>(anchors[i][2] + f * (anchors[i + 1][2] - anchors[i][2])));
  return out;
}

// A stable colour per voter: the hue comes from a hash of the id (FNV-1a).
std::string voter_colour(const std::string& voter) {
  std::uint32_t h = 2166136261u;
  for (const char c : voter) {
    h = (h ^ static_cast<std::uint8_t>(c)) * 16777619u;
  }
  std::ostringstream out;
  out << "hsl(" << h % 360 << ",85%," << 45 + (h >> 16) % 20 << "%)";
  return out.str();
}

}  // namespace

std::string render_svg(const Ensemble& ensemble, const Consensus& consensus,
                       std::span<const Votel> votels) {
  const ImageGrid& g = ensemble.grid();
  const double cw = g.cell_width();
  const double ch = g.cell_height();
  const double caption = 0.06 * std::max(g.width, g.height);
  std::ostringstream svg;
  svg.precision(6);
  const double display_width = 800.0;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << g.width << ' '
      << g.height + caption << "\" width=\"" << display_width << "\" height=\""
      << display_width * (g.height + caption) / g.width << "\">\n";
  svg << "<rect x=\"0\" y=\"0\" width=\"" << g.width << "\" height=\"" << g.height << "\" fill=\""
      << heat_colour(0) << "\"/>\n";

  // Heat map: density quantised to kLevels levels, equal neighbours along a row merged into one
  // rectangle, so a smooth 160 x 160 map takes a few thousand elements rather than 25,600.
  const std::span<const double> mass = ensemble.mass();
  const double peak = mass.empty() ? 0.0 : *std::max_element(mass.begin(), mass.end());
  svg << "<g shape-rendering=\"crispEdges\">\n";
  if (peak > 0.0) {
    for (int row = 0; row < g.rows; ++row) {
      int col = 0;
      while (col < g.cols) {
        const auto level_at = [&](int c) {
          const double v = mass[static_cast<std::size_t>(row) * g.cols + c] / peak;
          return std::clamp(static_cast<int>(std::lround(std::max(v, 0.0) * (kLevels - 1))), 0,
                            kLevels - 1);
        };
        const int level = level_at(col);
        int end = col + 1;
        while (end < g.cols && level_at(end) == level) {
          ++end;
        }
        if (level > 0) {
          svg << "<rect x=\"" << col * cw << "\" y=\"" << row * ch << "\" width=\""
              << (end - col) * cw << "\" height=\"" << ch << "\" fill=\"" << heat_colour(level)
              << "\"/>\n";
        }
        col = end;
      }
    }
  }
  svg << "</g>\n";

  // Votels: coloured squares, outlined so that they show on bright and dark cells alike. A large
  // crowd would bury the map, so at most kMaxVotelsDrawn are drawn (an even subsample) and the
  // squares shrink as the crowd grows.
  const std::size_t step = (votels.size() + kMaxVotelsDrawn - 1) / kMaxVotelsDrawn;
  const double side = std::max(g.width, g.height) / (votels.size() <= 100    ? 90.0
                                                     : votels.size() <= 1000 ? 150.0
                                                                             : 250.0);
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < votels.size(); i += std::max<std::size_t>(step, 1)) {
    const Votel& v = votels[i];
    svg << "<rect x=\"" << v.at.x - side / 2 << "\" y=\"" << v.at.y - side / 2 << "\" width=\""
        << side << "\" height=\"" << side << "\" fill=\"" << voter_colour(v.voter)
        << "\" stroke=\"#000\" stroke-width=\"" << side / 8 << "\"><title>"
        << rapteam::xml_escape(v.voter) << "</title></rect>\n";
    ++drawn;
  }

  // Region outlines: every cell edge between a region cell and a cell of another label.
  const auto label = [&](int col, int row) {
    if (col < 0 || row < 0 || col >= g.cols || row >= g.rows) {
      return 0;
    }
    return static_cast<int>(consensus.labels[static_cast<std::size_t>(row) * g.cols + col]);
  };
  for (const Region& region : consensus.regions) {
    const bool majority = consensus.majority && *consensus.majority == region.label;
    std::ostringstream path;
    path.precision(6);
    const int col0 = static_cast<int>(std::lround(region.bbox.x0 / cw));
    const int row0 = static_cast<int>(std::lround(region.bbox.y0 / ch));
    const int col1 = static_cast<int>(std::lround(region.bbox.x1 / cw));
    const int row1 = static_cast<int>(std::lround(region.bbox.y1 / ch));
    for (int row = row0; row < row1; ++row) {
      for (int col = col0; col < col1; ++col) {
        if (label(col, row) != region.label) {
          continue;
        }
        const double x = col * cw;
        const double y = row * ch;
        if (label(col, row - 1) != region.label)
          path << 'M' << x << ' ' << y << 'h' << cw;
        if (label(col, row + 1) != region.label)
          path << 'M' << x << ' ' << y + ch << 'h' << cw;
        if (label(col - 1, row) != region.label)
          path << 'M' << x << ' ' << y << 'v' << ch;
        if (label(col + 1, row) != region.label)
          path << 'M' << x + cw << ' ' << y << 'v' << ch;
      }
    }
    const double line = std::max(g.width, g.height) * (majority ? 0.006 : 0.003);
    svg << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\""
        << (majority ? "#00e5ff" : "#ffffff") << "\" stroke-width=\"" << line
        << "\" stroke-linecap=\"square\"><title>region " << region.label << ": " << region.votes
        << " votes, D = " << region.density_ratio << (majority ? " (majority)" : "")
        << "</title></path>\n";
    svg << "<text x=\"" << region.bbox.x0 << "\" y=\""
        << std::max(region.bbox.y0 - line, caption / 3)
        << "\" font-family=\"sans-serif\" font-size=\"" << caption * 0.35 << "\" fill=\""
        << (majority ? "#00e5ff" : "#ffffff") << "\">" << region.label
        << (majority ? " majority" : "") << "</text>\n";
  }

  svg << "<text x=\"" << caption * 0.2 << "\" y=\"" << g.height + caption * 0.68
      << "\" font-family=\"sans-serif\" font-size=\"" << caption * 0.34 << "\">" << votels.size()
      << " votes" << (drawn < votels.size() ? " (" + std::to_string(drawn) + " drawn)" : "") << ", "
      << consensus.regions.size() << " regions, threshold " << consensus.threshold << ", majority ";
  if (consensus.majority) {
    svg << *consensus.majority;
  } else {
    svg << "none";
  }
  svg << ", collaboration " << consensus.collaboration << "</text>\n</svg>\n";
  return svg.str();
}

}  // namespace rapteam::sdv
