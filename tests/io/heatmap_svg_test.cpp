// Heat-map SVG (io/heatmap_svg.hpp): one rect and one label per cell, the colour scale's ends, NaN cells,
// and mismatched shapes refused.
#include <cmath>
#include <string>

#include "check.hpp"
#include "minnorm/io/heatmap_svg.hpp"

using namespace minnorm::io;

static int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

int main() {
  Heatmap h;
  h.title = "test";
  h.row_labels = {"a", "b"};
  h.col_labels = {"1", "2", "3"};
  h.vmin = 0, h.vmax = 100;
  h.panels = {{"left", {{0, 50, 100}, {100, 25, NAN}}}, {"right", {{1, 2, 3}, {4, 5, 6}}}};
  const std::string svg = render_heatmap_svg(h);
  CHECK(svg.rfind("<svg", 0) == 0 && svg.find("</svg>") != std::string::npos);
  // 12 cells with stroke='white' (and the colour bar's segments, which have no stroke).
  CHECK(count(svg, "stroke='white'") == 12);
  CHECK(svg.find(">left</text>") != std::string::npos && svg.find(">right</text>") != std::string::npos);
  CHECK(svg.find("fill='#cccccc'") != std::string::npos);  // the NaN cell
  CHECK(svg.find(">-</text>") != std::string::npos);
  CHECK(detail::rgb_hex(detail::heat_colour(0)) == "#d73027");                    // low end: red
  CHECK(detail::rgb_hex(detail::heat_colour(1)) == "#66bd63");                    // high end: green
  CHECK(detail::rgb_hex(detail::heat_colour(2)) == "#66bd63");                    // clamped
  CHECK(count(svg, "fill='#d73027'") >= 1 && count(svg, "fill='#66bd63'") >= 2);  // the 0 and the two 100s
  Heatmap bad = h;
  bad.panels[1].values.pop_back();
  CHECK_THROWS(render_heatmap_svg(bad));
  bad = h;
  bad.panels[0].values[0].push_back(1);
  CHECK_THROWS(render_heatmap_svg(bad));
  return minnorm_test::report();
}
