// Heat-map SVG (io/heatmap_svg.hpp): one rect and one label per cell, the colour scale's ends, NaN cells,
// panels wrapped into rows, and mismatched shapes refused.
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
  // Panels in rows: 3 panels, 2 per row, make a narrower and taller figure with the same cells, and the row
  // labels once per row of panels; 0 (one row) is the figure of before.
  const auto size_of = [](const std::string& svg, const std::string& key) {
    const size_t p = svg.find(key + "='");
    return p == std::string::npos ? -1.0 : std::stod(svg.substr(p + key.size() + 2));
  };
  Heatmap three = h;
  three.panels.push_back({"third", {{7, 8, 9}, {10, 11, 12}}});
  const std::string one_row = render_heatmap_svg(three);
  three.panels_per_row = 2;
  const std::string two_rows = render_heatmap_svg(three);
  CHECK(count(one_row, "stroke='white'") == 18 && count(two_rows, "stroke='white'") == 18);
  CHECK(size_of(two_rows, "width") < size_of(one_row, "width") &&
        size_of(two_rows, "height") > size_of(one_row, "height"));
  CHECK(count(one_row, ">a</text>") == 1 && count(two_rows, ">a</text>") == 2);
  three.panels_per_row = 3;
  CHECK(render_heatmap_svg(three) == one_row);
  three.panels_per_row = -1;
  CHECK_THROWS(render_heatmap_svg(three));
  Heatmap bad = h;
  bad.panels[1].values.pop_back();
  CHECK_THROWS(render_heatmap_svg(bad));
  bad = h;
  bad.panels[0].values[0].push_back(1);
  CHECK_THROWS(render_heatmap_svg(bad));
  return minnorm_test::report();
}
