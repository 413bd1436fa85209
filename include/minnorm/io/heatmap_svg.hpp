// Heat maps as self-contained SVG (on io/svg.hpp's canvas): one or more panels side by side (or in rows of a few)
// sharing row and column labels and one colour scale (light red to green, with a colour bar), each cell coloured by its value and
// labelled with it. NaN cells are grey and show a dash.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "minnorm/io/svg.hpp"

namespace minnorm::io {

struct HeatmapPanel {
  std::string title{};
  std::vector<std::vector<double>> values{};  // values[row][column]
};

struct Heatmap {
  std::string title{}, xlabel{}, ylabel{}, colorbar_label{};
  std::vector<std::string> row_labels{}, col_labels{};  // rows top to bottom, columns left to right
  std::vector<HeatmapPanel> panels{};
  double vmin = 0, vmax = 1;  // the colour scale; values outside are clamped
  int decimals = 0;           // of the cell labels
  double cell_w = 44, cell_h = 28;
  std::vector<std::string> notes{};  // lines under the figure
  // Panels side by side per row of the figure (0: all in one row). Four 9-column panels in one row make a strip
  // about 8 times as wide as high, whose labels are unreadable at page width; two per row are not.
  int panels_per_row = 0;
};

namespace detail {
// A light red - yellow - green scale (ColorBrewer RdYlGn without its darkest ends), so black cell labels stay
// readable on every colour (the canvas writes black text); t in [0, 1], linear in RGB between 7 stops.
inline std::array<double, 3> heat_colour(double t) {
  static const double stops[7][3] = {{215, 48, 39},   {244, 109, 67},  {253, 174, 97}, {254, 224, 139},
                                     {217, 239, 139}, {166, 217, 106}, {102, 189, 99}};
  t = std::clamp(t, 0.0, 1.0) * 6;
  const int i = std::min(5, static_cast<int>(t));
  const double w = t - i;
  return {(1 - w) * stops[i][0] + w * stops[i + 1][0], (1 - w) * stops[i][1] + w * stops[i + 1][1],
          (1 - w) * stops[i][2] + w * stops[i + 1][2]};
}
inline std::string rgb_hex(const std::array<double, 3>& c) {
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(std::lround(c[0])), static_cast<int>(std::lround(c[1])),
                static_cast<int>(std::lround(c[2])));
  return b;
}
}  // namespace detail

inline std::string render_heatmap_svg(const Heatmap& h) {
  const size_t rows = h.row_labels.size(), cols = h.col_labels.size();
  for (const HeatmapPanel& p : h.panels) {
    if (p.values.size() != rows)
      throw std::invalid_argument("heatmap panel '" + p.title + "' has " + std::to_string(p.values.size()) +
                                  " rows, expected " + std::to_string(rows));
    for (const auto& r : p.values)
      if (r.size() != cols)
        throw std::invalid_argument("heatmap panel '" + p.title + "' has a row of " + std::to_string(r.size()) +
                                    " values, expected " + std::to_string(cols));
  }
  size_t label_chars = 0;
  for (const auto& s : h.row_labels) label_chars = std::max(label_chars, s.size());
  const double ml = 30 + 6.5 * static_cast<double>(label_chars), gap = 24, bar_w = 90;
  const double top = h.title.empty() ? 30 : 56, pw = h.cell_w * static_cast<double>(cols),
               ph = h.cell_h * static_cast<double>(rows);
  if (h.panels_per_row < 0) throw std::invalid_argument("heatmap: panels_per_row " + std::to_string(h.panels_per_row));
  const size_t n = h.panels.size();
  const size_t per =
      std::max<size_t>(1, h.panels_per_row == 0 ? n : std::min(n, static_cast<size_t>(h.panels_per_row)));
  const size_t bands = std::max<size_t>(1, (n + per - 1) / per);
  // One band per row of panels: the panel titles above (26), the cells, the column labels and x label below (52).
  const double band = 26 + ph + 52, np = static_cast<double>(per);
  const double width = ml + np * pw + (np - 1) * gap + bar_w, bottom = 52 + 16 * static_cast<double>(h.notes.size());
  const double last_top = top + band * static_cast<double>(bands - 1);
  SvgCanvas c(width, last_top + ph + bottom);
  if (!h.title.empty()) c.text(width / 2, 24, h.title, 15, "middle");
  auto colour = [&](double v) { return detail::heat_colour((v - h.vmin) / (h.vmax - h.vmin)); };
  for (size_t p = 0; p < h.panels.size(); ++p) {
    const HeatmapPanel& pan = h.panels[p];
    const double x0 = ml + static_cast<double>(p % per) * (pw + gap), y0 = top + band * static_cast<double>(p / per);
    c.text(x0 + pw / 2, y0 - 10, pan.title, 13, "middle");
    for (size_t r = 0; r < rows; ++r)
      for (size_t k = 0; k < cols; ++k) {
        const double v = pan.values[r][k], x = x0 + h.cell_w * static_cast<double>(k),
                     y = y0 + h.cell_h * static_cast<double>(r);
        if (!std::isfinite(v)) {
          c.rect(x, y, h.cell_w, h.cell_h, "#cccccc", "white");
          c.text(x + h.cell_w / 2, y + h.cell_h / 2 + 4, "-", 11, "middle");
          continue;
        }
        const auto rgb = colour(v);
        c.rect(x, y, h.cell_w, h.cell_h, detail::rgb_hex(rgb), "white");
        char b[32];
        std::snprintf(b, sizeof b, "%.*f", h.decimals, v);
        c.text(x + h.cell_w / 2, y + h.cell_h / 2 + 4, b, 10, "middle");
      }
    for (size_t k = 0; k < cols; ++k)
      c.text(x0 + h.cell_w * (static_cast<double>(k) + 0.5), y0 + ph + 14, h.col_labels[k], 10, "middle");
    c.text(x0 + pw / 2, y0 + ph + 32, h.xlabel, 11, "middle");
  }
  for (size_t b = 0; b < bands; ++b) {
    const double y0 = top + band * static_cast<double>(b);
    for (size_t r = 0; r < rows; ++r)
      c.text(ml - 6, y0 + h.cell_h * (static_cast<double>(r) + 0.5) + 4, h.row_labels[r], 10, "end");
    if (!h.ylabel.empty()) c.text(12, y0 + ph / 2, h.ylabel, 11, "middle", -90);
  }
  // Colour bar.
  const double bx = width - bar_w + 16, bw = 14;
  const int nseg = 40;
  for (int i = 0; i < nseg; ++i) {
    const double f0 = static_cast<double>(i) / nseg;
    c.rect(bx, top + ph * (1 - f0 - 1.0 / nseg), bw, ph / nseg + 0.5,
           detail::rgb_hex(detail::heat_colour(f0 + 0.5 / nseg)));
  }
  c.rect(bx, top, bw, ph, "none", "#444");
  for (double t : detail::nice_ticks(h.vmin, h.vmax, 4)) {
    const double y = top + ph * (1 - (t - h.vmin) / (h.vmax - h.vmin));
    c.line(bx + bw, y, bx + bw + 4, y, "#444");
    c.text(bx + bw + 6, y + 3, short_number(t), 10);
  }
  if (!h.colorbar_label.empty()) c.text(bx + bw / 2, top - 10, h.colorbar_label, 11, "middle");
  for (size_t i = 0; i < h.notes.size(); ++i)
    c.text(ml, last_top + ph + 52 + 16 * static_cast<double>(i), h.notes[i], 10);
  return c.str();
}

inline void write_heatmap_svg(const std::string& path, const Heatmap& h) {
  write_file_atomic(path, render_heatmap_svg(h));
}

}  // namespace minnorm::io
