#include "experiment/svg.h"
#include "support/xml_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace csl::experiment {
namespace {

constexpr std::array<const char*, 6> kColours = {"#1f77b4", "#d62728", "#2ca02c",
                                                 "#9467bd", "#ff7f0e", "#8c564b"};

// Local metres -> SVG pixels: the square area into a plot of `size` pixels at `margin`.
struct Axes {
  double side, size, margin;
  [[nodiscard]] double x(double metres) const { return margin + (metres / side + 0.5) * size; }
  [[nodiscard]] double y(double metres) const { return margin + (0.5 - metres / side) * size; }
};

std::string polyline(const Axes& a, const std::vector<sim::Vec2>& points, const char* colour,
                     const char* extra) {
  if (points.size() < 2) return {};
  std::string s = "<polyline fill=\"none\" stroke=\"" + std::string(colour) + "\" " + extra +
                  " points=\"";
  for (const sim::Vec2& p : points) s += fmt::format("{:.1f},{:.1f} ", a.x(p.x()), a.y(p.y()));
  s += "\"/>\n";
  return s;
}

}  // namespace

std::string trajectories_svg(const TrajectoryFigure& f) {
  const Axes a{f.side, 600, 60};
  const double width = a.size + 2 * a.margin + 190, height = a.size + 2 * a.margin;
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      width, height, width, height);
  s += fmt::format("<text x=\"{:.0f}\" y=\"30\" font-size=\"15\">{}</text>\n", a.margin,
                   escape_xml_text(f.title));
  s += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"{:.0f}\" height=\"{:.0f}\" "
                   "fill=\"none\" stroke=\"#444\"/>\n",
                   a.margin, a.margin, a.size, a.size);
  const double half_km = f.side / 2000;
  for (int k = 0; k <= 10; ++k) {  // ticks every tenth of the side, labelled in km
    const double m = -f.side / 2 + f.side * k / 10;
    const double km = -half_km + 2 * half_km * k / 10;
    s += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#eee\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4:g}</text>\n",
                     a.x(m), a.margin, a.margin + a.size, a.margin + a.size + 16, km);
    s += fmt::format("<line x1=\"{1:.1f}\" y1=\"{0:.1f}\" x2=\"{2:.1f}\" y2=\"{0:.1f}\" stroke=\"#eee\"/>"
                     "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:g}</text>\n",
                     a.y(m), a.margin, a.margin + a.size, a.margin - 6, a.y(m) + 4, km);
  }
  s += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"middle\">east (km)</text>\n",
                   a.margin + a.size / 2, a.margin + a.size + 36);
  s += fmt::format("<text x=\"18\" y=\"{:.0f}\" transform=\"rotate(-90 18 {:.0f})\" "
                   "text-anchor=\"middle\">north (km)</text>\n",
                   a.margin + a.size / 2, a.margin + a.size / 2);
  for (std::size_t i = 0; i < f.vehicles.size(); ++i) {
    const FigureVehicle& v = f.vehicles[i];
    const char* colour = kColours[i % kColours.size()];
    s += polyline(a, v.optimal_route, colour, "stroke-width=\"1.5\" stroke-dasharray=\"6,4\" opacity=\"0.8\"");
    s += polyline(a, v.flown, colour, "stroke-width=\"2\"");
    // The start: a triangle pointing along the heading.
    const sim::Vec2 p = v.start.position;
    const double h = v.start.heading, r = f.side / 80;
    const sim::Vec2 tip = p + r * sim::Vec2(std::cos(h), std::sin(h));
    const sim::Vec2 left = p + 0.6 * r * sim::Vec2(std::cos(h + 2.4), std::sin(h + 2.4));
    const sim::Vec2 right = p + 0.6 * r * sim::Vec2(std::cos(h - 2.4), std::sin(h - 2.4));
    s += fmt::format("<polygon fill=\"{}\" points=\"{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}\"/>\n",
                     colour, a.x(tip.x()), a.y(tip.y()), a.x(left.x()), a.y(left.y()),
                     a.x(right.x()), a.y(right.y()));
    const double ly = a.margin + 20 + 44.0 * static_cast<double>(i);
    const double lx = a.margin + a.size + 20;
    s += fmt::format("<line x1=\"{0:.0f}\" y1=\"{1:.0f}\" x2=\"{2:.0f}\" y2=\"{1:.0f}\" stroke=\"{3}\" stroke-width=\"2\"/>"
                     "<text x=\"{4:.0f}\" y=\"{5:.0f}\">{6} flown (Dubins)</text>\n",
                     lx, ly, lx + 30, colour, lx + 36, ly + 4, escape_xml_text(v.id));
    s += fmt::format("<line x1=\"{0:.0f}\" y1=\"{1:.0f}\" x2=\"{2:.0f}\" y2=\"{1:.0f}\" stroke=\"{3}\" stroke-dasharray=\"6,4\"/>"
                     "<text x=\"{4:.0f}\" y=\"{5:.0f}\">{6} point-mass optimum</text>\n",
                     lx, ly + 18, lx + 30, colour, lx + 36, ly + 22, escape_xml_text(v.id));
  }
  for (const FigurePoint& p : f.points) {
    s += fmt::format("<circle cx=\"{0:.1f}\" cy=\"{1:.1f}\" r=\"4\" fill=\"white\" stroke=\"black\"/>"
                     "<text x=\"{2:.1f}\" y=\"{3:.1f}\" font-size=\"10\">{4}</text>\n",
                     a.x(p.position.x()), a.y(p.position.y()), a.x(p.position.x()) + 6,
                     a.y(p.position.y()) - 6, escape_xml_text(p.label));
  }
  s += "</svg>\n";
  return s;
}

std::string breakdown_svg(const std::string& title, const std::vector<BreakdownBar>& bars) {
  const double left = 200, bar_width = 560, bar_height = 34, top = 70;
  const double width = left + bar_width + 40;
  const double height = top + 60.0 * static_cast<double>(bars.size()) + 70;
  const std::array<const char*, 3> colours = {"#d62728", "#ff7f0e", "#1f77b4"};
  const std::array<const char*, 3> names = {"CSL (1)", "allocation (2)", "flying (3)"};
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"20\" y=\"30\" font-size=\"15\">{2}</text>\n",
      width, height, escape_xml_text(title));
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const BreakdownBar& b = bars[i];
    const double y = top + 60.0 * static_cast<double>(i);
    const double total = std::max(1e-12, b.csl + b.allocation + b.flying);
    const std::array<double, 3> parts = {b.csl, b.allocation, b.flying};
    s += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" text-anchor=\"end\">{}</text>\n", left - 10,
                     y + bar_height / 2 + 4, escape_xml_text(b.label));
    double x = left;
    std::string caption;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const double w = bar_width * parts[k] / total;
      // The overheads are drawn at least 2 px wide so that they stay visible; flying
      // takes the rest of the bar.
      const double drawn = k + 1 == parts.size() ? left + bar_width - x
                           : parts[k] > 0        ? std::max(w, 2.0)
                                                 : 0;
      s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.0f}\" width=\"{:.2f}\" height=\"{:.0f}\" fill=\"{}\"/>\n",
                       x, y, drawn, bar_height, colours[k]);
      x += drawn;
      caption += fmt::format("{}{} {:.2f} % ({:.2f} s)", k ? ", " : "", names[k],
                             100 * parts[k] / total, parts[k]);
    }
    s += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"10\">{}</text>\n", left,
                     y + bar_height + 13, escape_xml_text(caption));
  }
  const double ly = height - 30;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double lx = left + 170.0 * static_cast<double>(k);
    s += fmt::format("<rect x=\"{:.0f}\" y=\"{:.0f}\" width=\"14\" height=\"14\" fill=\"{}\"/>"
                     "<text x=\"{:.0f}\" y=\"{:.0f}\">{}</text>\n",
                     lx, ly - 11, colours[k], lx + 20, ly, names[k]);
  }
  s += "</svg>\n";
  return s;
}

}  // namespace csl::experiment
