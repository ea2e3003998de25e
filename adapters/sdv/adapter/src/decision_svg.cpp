#include <algorithm>
#include <sstream>
#include <unordered_map>

#include <rapteam/core/xml_escape.hpp>
#include <rapteam/sdv/ensemble.hpp>
#include <rapteam/sdv/svg.hpp>
#include <rapteam/sdv_adapter/decision_svg.hpp>

namespace rapteam::sdv_adapter {

std::string render_decision_svg(const Decision& decision, const sdv::SessionOptions& options,
                                const std::vector<Candidate>& candidates) {
  // V_k: each voter's last votel, in the order voters first voted (as the outcome lists them).
  std::unordered_map<std::string, std::size_t> last;
  const std::vector<sdv::Votel>& all = decision.outcome.votels;
  for (std::size_t i = 0; i < all.size(); ++i) {
    last[all[i].voter] = i;
  }
  std::vector<sdv::Votel> finals;
  finals.reserve(decision.outcome.voters.size());
  for (const sdv::VoterOutcome& v : decision.outcome.voters) {
    finals.push_back(all.at(last.at(v.voter)));
  }
  sdv::Ensemble ensemble(options.grid, options.covariance, options.kernel);
  std::vector<sdv::Placement> placements;
  placements.reserve(finals.size());
  for (const sdv::Votel& v : finals) {
    placements.push_back(
        {v.at, v.covariance ? ensemble.kernel(*v.covariance) : sdv::Ensemble::default_kernel});
  }
  ensemble.assign(placements);
  std::string svg = sdv::render_svg(ensemble, decision.outcome.consensus, finals);

  const sdv::ImageGrid& g = options.grid;
  const double unit = std::max(g.width, g.height);
  std::ostringstream marks;
  marks.precision(6);
  for (const Candidate& c : candidates) {
    const bool chosen = decision.choice && decision.choice->name == c.name;
    marks << "<circle cx=\"" << c.at.x << "\" cy=\"" << c.at.y << "\" r=\"" << unit * 0.018
          << "\" fill=\"none\" stroke=\"" << (chosen ? "#ffea00" : "#bdbdbd")
          << "\" stroke-width=\"" << unit * (chosen ? 0.007 : 0.003) << "\"/>\n";
    // The label goes right of the mark; when it would run off the image (its width estimated at
    // 0.6 em a character, about what a sans-serif font takes) it goes under the mark (over it at
    // the bottom edge), ending at the image's right edge, clear of its neighbours' labels.
    const std::string label = rapteam::xml_escape(c.name) + (chosen ? " (chosen)" : "");
    const double font = unit * 0.022;
    const double width = 0.6 * font * static_cast<double>(c.name.size() + (chosen ? 9 : 0));
    double x = c.at.x + unit * 0.022;
    double y = c.at.y + unit * 0.008;
    const bool overflows = x + width > g.width;
    if (overflows) {
      x = g.width - unit * 0.005;
      y = c.at.y + unit * 0.018 + font * 1.1;
      if (y > g.height) {
        y = c.at.y - unit * 0.018 - font * 0.3;
      }
    }
    marks << "<text x=\"" << x << "\" y=\"" << y << "\""
          << (overflows ? " text-anchor=\"end\"" : "") << " font-family=\"sans-serif\" font-size=\""
          << font << "\" fill=\"" << (chosen ? "#ffea00" : "#e0e0e0") << "\">" << label
          << "</text>\n";
  }
  const std::string end = "</svg>";
  const auto at = svg.rfind(end);
  svg.insert(at == std::string::npos ? svg.size() : at, marks.str());
  return svg;
}

}  // namespace rapteam::sdv_adapter
