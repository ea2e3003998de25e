#pragma once

#include <optional>
#include <ostream>
#include <span>
#include <string>

#include "rapteam/rescue/score.hpp"
#include "rapteam/rescue/simulation.hpp"

namespace rapteam::rescue {

/// A rectangle of the city, in metres (x east, y north).
struct CityRect {
  double xmin = 0;
  double ymin = 0;
  double xmax = 0;
  double ymax = 0;
};

/// How to draw the city map.
struct CityMapOptions {
  double width_px = 1200.0;  ///< the map is scaled to this width; the height follows
  std::string title;         ///< default: "<scenario name>, step N"
  bool show_streets = true;
  bool show_units = true;
  bool show_civilians = true;
  bool show_legend = true;
  /// The camera's frame (the camera over the city, docs/rescue.md): a dashed magenta outline,
  /// `id="camera-frame"`, clipped to the city and drawn on top of everything else. None: no frame.
  std::optional<CityRect> camera_frame;
};

/// Writes the city as it is now as a standalone SVG document: buildings coloured by fire state
/// (RoboCup Rescue viewer colours), refuges outlined, brigades (red circles), robots (blue
/// squares), paramedics (white crosses) and civilians (dots: found, rescued, dead), with a legend
/// and the current scores.
void write_city_map_svg(std::ostream& out, const Simulation& sim,
                        const CityMapOptions& options = {});

/// How to draw the score plot.
struct ScorePlotOptions {
  double width_px = 800.0;
  double height_px = 560.0;
  std::string title = "Scores over time";
};

/// Writes the scores over time as a standalone SVG document: the share of the city destroyed by
/// fire (percent) above, RoboCup Rescue's score below, against the step.
void write_score_plot_svg(std::ostream& out, std::span<const ScoreSample> history,
                          const ScorePlotOptions& options = {});

}  // namespace rapteam::rescue
