// Self-contained SVG figures: a low-level canvas (lines, polylines, rectangles, text) and
// line-plot panels stacked vertically with axes, ticks, legend and optional log axes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "minnorm/io/atomic_file.hpp"
#include "minnorm/io/format.hpp"

namespace minnorm::io {

inline const char* palette(size_t i) {
  static const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                 "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return colors[i % 10];
}

class SvgCanvas {
 public:
  SvgCanvas(double width, double height) : w_(width), h_(height) {}
  void line(double x1, double y1, double x2, double y2, const std::string& color, double width = 1,
            bool dashed = false) {
    os_ << "<line x1='" << f(x1) << "' y1='" << f(y1) << "' x2='" << f(x2) << "' y2='" << f(y2) << "' stroke='" << color
        << "' stroke-width='" << width << "'" << (dashed ? " stroke-dasharray='6,4'" : "") << "/>\n";
  }
  void polyline(const std::vector<double>& xs, const std::vector<double>& ys, const std::string& color,
                double width = 1.5, bool dashed = false) {
    if (xs.empty()) return;
    os_ << "<polyline fill='none' stroke='" << color << "' stroke-width='" << width << "'"
        << (dashed ? " stroke-dasharray='6,4'" : "") << " points='";
    for (size_t i = 0; i < xs.size(); ++i) os_ << f(xs[i]) << "," << f(ys[i]) << " ";
    os_ << "'/>\n";
  }
  void rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke = "none") {
    os_ << "<rect x='" << f(x) << "' y='" << f(y) << "' width='" << f(w) << "' height='" << f(h) << "' fill='" << fill
        << "' stroke='" << stroke << "'/>\n";
  }
  void circle(double x, double y, double r, const std::string& fill) {
    os_ << "<circle cx='" << f(x) << "' cy='" << f(y) << "' r='" << f(r) << "' fill='" << fill << "'/>\n";
  }
  // anchor: start | middle | end
  void text(double x, double y, const std::string& s, double size = 12, const std::string& anchor = "start",
            double rotate = 0) {
    os_ << "<text x='" << f(x) << "' y='" << f(y) << "' font-size='" << size << "' text-anchor='" << anchor
        << "' font-family='sans-serif'";
    if (rotate != 0) os_ << " transform='rotate(" << rotate << " " << f(x) << " " << f(y) << ")'";
    os_ << ">" << escape(s) << "</text>\n";
  }
  std::string str() const {
    std::ostringstream o;
    o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w_ << "' height='" << h_ << "' viewBox='0 0 " << w_ << " "
      << h_ << "'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << os_.str() << "</svg>\n";
    return o.str();
  }
  void write(const std::string& path) const { write_file_atomic(path, str()); }

 private:
  static std::string f(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", std::isfinite(v) ? v : 0.0);
    return b;
  }
  static std::string escape(const std::string& s) {
    std::string o;
    for (char c : s) {
      if (c == '<')
        o += "&lt;";
      else if (c == '>')
        o += "&gt;";
      else if (c == '&')
        o += "&amp;";
      else
        o += c;
    }
    return o;
  }
  double w_, h_;
  std::ostringstream os_;
};

// Members all have default initializers so that partial brace-initialization is warning-free.
struct Series {
  std::string label{};
  std::vector<double> x{}, y{};
  std::string color{};  // empty: palette by index
  bool dashed = false;
  bool markers = false;
};

struct Panel {
  std::string title{}, xlabel{}, ylabel{};
  std::vector<Series> series{};
  bool log_y = false;
  bool log_x = false;  // a log x axis (points with x <= 0 are left out)
  double y_min = std::numeric_limits<double>::quiet_NaN(), y_max = std::numeric_limits<double>::quiet_NaN();
};

struct Figure {
  std::string title{};
  double width = 820, panel_height = 280;
  std::vector<Panel> panels;
};

namespace detail {
inline std::vector<double> nice_ticks(double lo, double hi, int target = 5) {
  std::vector<double> t;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double n = raw / mag, step = (n < 1.5 ? 1 : n < 3 ? 2 : n < 7 ? 5 : 10) * mag;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0 : v);
  return t;
}
// Ticks of a log axis from 10^lo to 10^hi, as log10 of round values: 1, 2, 5 x 10^k over at most two decades,
// 1 and 3 x 10^k over at most four, and every decade (or every few) beyond.
inline std::vector<double> log_ticks(double lo, double hi) {
  const double span = hi - lo;
  std::vector<double> mantissas = span <= 2   ? std::vector<double>{1, 2, 5}
                                  : span <= 4 ? std::vector<double>{1, 3}
                                              : std::vector<double>{1};
  const int every = span <= 8 ? 1 : static_cast<int>(std::ceil(span / 8));
  std::vector<double> t;
  for (int k = static_cast<int>(std::floor(lo)); k <= static_cast<int>(std::ceil(hi)); ++k) {
    if (k % every != 0) continue;
    for (double m : mantissas) {
      const double v = k + std::log10(m);
      if (v >= lo - 1e-9 && v <= hi + 1e-9) t.push_back(v);
    }
  }
  return t.size() >= 2 ? t : nice_ticks(lo, hi);  // (a range too narrow for two round values: even spacing)
}
}  // namespace detail

inline std::string render_svg(const Figure& fig) {
  const double top = fig.title.empty() ? 10 : 34, ml = 70, mr = 170, mt = 28, mb = 44;
  SvgCanvas c(fig.width, top + fig.panel_height * static_cast<double>(fig.panels.size()));
  if (!fig.title.empty()) c.text(fig.width / 2, 22, fig.title, 15, "middle");
  for (size_t p = 0; p < fig.panels.size(); ++p) {
    const Panel& pan = fig.panels[p];
    const double y0 = top + fig.panel_height * static_cast<double>(p), px = ml, py = y0 + mt, pw = fig.width - ml - mr,
                 ph = fig.panel_height - mt - mb;
    auto tr = [&](double v) { return pan.log_y ? std::log10(std::max(v, 1e-300)) : v; };
    auto tx = [&](double v) { return pan.log_x ? std::log10(std::max(v, 1e-300)) : v; };
    auto shown = [&](double x, double y) {
      return std::isfinite(x) && std::isfinite(y) && !(pan.log_y && y <= 0) && !(pan.log_x && x <= 0);
    };
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (const auto& s : pan.series)
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!shown(s.x[i], s.y[i])) continue;
        xlo = std::min(xlo, tx(s.x[i])), xhi = std::max(xhi, tx(s.x[i]));
        ylo = std::min(ylo, tr(s.y[i])), yhi = std::max(yhi, tr(s.y[i]));
      }
    if (!std::isfinite(xlo)) xlo = 0, xhi = 1, ylo = 0, yhi = 1;
    if (std::isfinite(pan.y_min)) ylo = tr(pan.y_min);
    if (std::isfinite(pan.y_max)) yhi = tr(pan.y_max);
    if (xhi <= xlo) xhi = xlo + 1;
    if (yhi <= ylo) yhi = ylo + 1;
    const double pad = 0.04 * (yhi - ylo);
    ylo -= pad, yhi += pad;
    auto Xt = [&](double t) { return px + pw * (t - xlo) / (xhi - xlo); };  // t on the axis' scale
    auto X = [&](double v) { return Xt(tx(v)); };
    auto Y = [&](double v) { return py + ph * (1 - (tr(v) - ylo) / (yhi - ylo)); };
    c.rect(px, py, pw, ph, "none", "#444");
    c.text(px + pw / 2, y0 + 18, pan.title, 13, "middle");
    // (A log x axis is labelled with the values themselves, at round ones.)
    for (double t : pan.log_x ? detail::log_ticks(xlo, xhi) : detail::nice_ticks(xlo, xhi)) {
      c.line(Xt(t), py + ph, Xt(t), py + ph + 4, "#444");
      c.line(Xt(t), py, Xt(t), py + ph, "#eee");
      c.text(Xt(t), py + ph + 16, short_number(pan.log_x ? std::pow(10.0, t) : t), 10, "middle");
    }
    for (double t : detail::nice_ticks(ylo, yhi)) {
      const double yy = py + ph * (1 - (t - ylo) / (yhi - ylo));
      c.line(px - 4, yy, px, yy, "#444");
      c.line(px, yy, px + pw, yy, "#eee");
      c.text(px - 6, yy + 3, pan.log_y ? "1e" + short_number(t) : short_number(t), 10, "end");
    }
    c.text(px + pw / 2, py + ph + 34, pan.xlabel, 11, "middle");
    c.text(px - 52, py + ph / 2, pan.ylabel, 11, "middle", -90);
    for (size_t k = 0; k < pan.series.size(); ++k) {
      const Series& s = pan.series[k];
      const std::string col = s.color.empty() ? palette(k) : s.color;
      std::vector<double> xs, ys;
      auto flush = [&] {
        c.polyline(xs, ys, col, 1.5, s.dashed);
        xs.clear(), ys.clear();
      };
      for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!shown(s.x[i], s.y[i])) {
          flush();
          continue;
        }
        const double yy = std::clamp(Y(s.y[i]), py, py + ph);
        xs.push_back(X(s.x[i])), ys.push_back(yy);
        if (s.markers) c.circle(X(s.x[i]), yy, 3, col);
      }
      flush();
      const double ly = py + 12 + 16 * static_cast<double>(k);
      c.line(px + pw + 10, ly - 4, px + pw + 30, ly - 4, col, 2, s.dashed);
      c.text(px + pw + 34, ly, s.label, 11);
    }
  }
  return c.str();
}

inline void write_svg(const std::string& path, const Figure& fig) { write_file_atomic(path, render_svg(fig)); }

}  // namespace minnorm::io
