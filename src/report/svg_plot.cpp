#include "ttql/report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>

#include "ttql/report/report_text.hpp"

namespace ttql {
namespace {

std::string fmt(double v) {  // pixel coordinates: one decimal, never "-0.0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", std::fabs(v) < 0.05 ? 0.0 : v);
  return buf;
}

double nice_step(double lo, double hi) {
  const double raw = (hi - lo) / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  return (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
}

bool showable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// "10^4" as SVG text with a raised exponent.
std::string tick_markup(const std::string& label) {
  const auto caret = label.find('^');
  if (caret == std::string::npos) return html_escape(label);
  return html_escape(label.substr(0, caret)) + "<tspan dy=\"-5\" font-size=\"9\">" + html_escape(label.substr(caret + 1)) +
         "</tspan>";
}

}  // namespace

double Scale::operator()(double v) const {
  const auto f = [this](double x) {
    if (!log) return x;
    if (linthresh <= 0) return std::log10(x);
    const double a = std::fabs(x);
    return a <= linthresh ? x / linthresh : std::copysign(1 + std::log10(a / linthresh), x);
  };
  return range_lo + (f(v) - f(domain_lo)) / (f(domain_hi) - f(domain_lo)) * (range_hi - range_lo);
}

SymlogAxis symlog_axis(const std::vector<double>& values) {
  double smallest = INFINITY, lo = 0, hi = -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    if (v != 0) smallest = std::min(smallest, std::fabs(v));
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  const auto next_decade = [](double a) { return std::pow(10.0, std::ceil(std::log10(a) - 1e-9)); };
  const double t = std::isfinite(smallest) ? std::pow(10.0, std::floor(std::log10(smallest) + 1e-9)) : 1.0;
  return {lo < 0 ? -std::max(t, next_decade(-lo)) : 0.0, hi > 0 ? std::max(t, next_decade(hi)) : t, t};
}

std::vector<double> symlog_ticks(const SymlogAxis& a) {
  std::vector<double> out;
  const auto side = [&](double end, double sign) {  // t, 10t, ... up to |end|
    const int decades = static_cast<int>(std::lround(std::log10(std::fabs(end) / a.linthresh)));
    const int every = decades + 1 > 6 ? 2 : 1;
    for (int k = 0; k <= decades; k += every) out.push_back(sign * a.linthresh * std::pow(10.0, k));
  };
  if (a.lo < 0) side(a.lo, -1);
  std::reverse(out.begin(), out.end());
  out.push_back(0);
  side(a.hi, 1);
  return out;
}

double estimated_text_width(const std::string& text, double font_size) {
  double em = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: counted with its lead
    if (c >= 0x80) em += 0.95;         // non-ASCII (Greek, dashes, ≤): counted wide
    else if (std::string_view("MWmw@%").find(static_cast<char>(c)) != std::string_view::npos) em += 0.95;
    else if (std::isupper(c)) em += 0.75;
    else em += 0.62;
  }
  return em * font_size;
}

std::vector<std::string> wrap_text(const std::string& text, double width, double font_size) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream words(text);
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && estimated_text_width(longer, font_size) > width) lines.push_back(line), line = word;
    else line = longer;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

std::pair<double, double> axis_domain(const std::vector<double>& values, bool log) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values)
    if (showable(v, log)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) return log ? std::pair{1.0, 10.0} : std::pair{0.0, 1.0};
  if (log) {
    double a = std::pow(10.0, std::floor(std::log10(lo) + 1e-9)), b = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
    if (b <= a) b = a * 10;
    return {a, b};
  }
  if (lo == hi) return {lo - 1, hi + 1};
  const double step = nice_step(lo, hi);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::vector<double> axis_ticks(double lo, double hi, bool log) {
  std::vector<double> out;
  if (log) {
    const int a = static_cast<int>(std::ceil(std::log10(lo) - 1e-9)), b = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
    const int every = b - a + 1 > 8 ? 2 : 1;
    for (int k = a; k <= b; k += every) out.push_back(std::pow(10.0, k));
    return out;
  }
  const double step = nice_step(lo, hi);
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; ++k) out.push_back(k * step == 0 ? 0.0 : k * step);
  return out;
}

std::string tick_label(double v, bool log, double step) {
  char buf[48];
  if (log) {
    const int k = static_cast<int>(std::lround(std::log10(v)));
    if (k > 3 || k < -2) return "10^" + std::to_string(k);
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, -k), v);
    return buf;
  }
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return buf;
}

std::string series_color(std::size_t i, std::size_t n) {
  static const char* okabe_ito[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000"};
  if (n <= 7) return okabe_ito[i % 7];
  char buf[32];
  std::snprintf(buf, sizeof buf, "hsl(%d,70%%,40%%)", static_cast<int>(300.0 * static_cast<double>(i) / static_cast<double>(n - 1)));
  return buf;
}

std::string render_svg(const Plot& p) {
  // Collect what each axis must show.
  std::vector<double> xs, ys;
  bool symlog = false;
  for (const auto& s : p.series)
    for (const auto& [x, y] : s.points) xs.push_back(x), ys.push_back(y), symlog |= p.y_log && std::isfinite(y) && y <= 0;
  for (const auto& e : p.error_bars) xs.push_back(e.x), ys.push_back(e.lo), ys.push_back(e.hi);
  if (p.reference_y) ys.push_back(*p.reference_y);
  const auto [x0, x1] = p.x_domain ? *p.x_domain : axis_domain(xs, p.x_log);
  const SymlogAxis sym = symlog ? symlog_axis(ys) : SymlogAxis{0, 0, 0};
  const auto [y0, y1] = symlog ? std::pair{sym.lo, sym.hi} : p.y_domain ? *p.y_domain : axis_domain(ys, p.y_log);
  const bool y_shows_all = !p.y_log || symlog;
  const auto y_showable = [&](double v) { return y_shows_all ? std::isfinite(v) : showable(v, true); };

  // Wrapped texts: the title over the plot, the legend entries right of it.
  const double left = 64, right = 230, bottom = 46, legend_text_width = right - 12 - 22 - 6;
  const std::vector<std::string> title = wrap_text(p.title, p.width - left - 8, 13 * 1.1);  // bold: a tenth wider
  const double top = 30 + 16.0 * static_cast<double>(title.size() - 1);
  struct Entry {
    std::string swatch;  // SVG drawn at (lx, ly) by `swatch_at`
    std::vector<std::string> lines;
  };
  std::vector<Entry> legend;
  auto add_entry = [&](std::string swatch, const std::string& text) {
    legend.push_back({std::move(swatch), wrap_text(text, legend_text_width, 11)});
  };
  bool any_highlight = false;
  for (const auto& s : p.series) {
    any_highlight |= !s.highlighted.empty();
    add_entry("<path d=\"M{x} {y}h16\" stroke=\"" + s.color + "\" stroke-width=\"2\"" + (s.dashed ? " stroke-dasharray=\"5 3\"" : "") + "/>", s.name);
  }
  if (p.reference_y && !p.reference_label.empty()) add_entry("<path d=\"M{x} {y}h16\" stroke=\"#444\" stroke-dasharray=\"6 4\"/>", p.reference_label);
  if (any_highlight && !p.highlight_label.empty())
    add_entry("<circle cx=\"{x8}\" cy=\"{y}\" r=\"4.5\" fill=\"none\" stroke=\"#d00\" stroke-width=\"1.5\"/>", p.highlight_label);
  if (symlog)
    add_entry("", "y axis: logarithmic, linear within ±" + tick_label(sym.linthresh, true, 0) + " (values ≤ 0 occur)");
  double legend_h = 6;
  for (const auto& e : legend) legend_h += 16 + 13.0 * static_cast<double>(e.lines.size() - 1);
  const double plot_w = p.width - left - right;
  const double plot_h = p.height - top - bottom;
  const double height = std::max<double>(p.height, top + legend_h + 10);
  const Scale sx{x0, x1, left, left + plot_w, p.x_log};
  const Scale sy{y0, y1, top + plot_h, top, p.y_log, sym.linthresh};
  auto in_x = [&](double x) { return showable(x, p.x_log) && x >= x0 * (1 - 1e-12) && x <= x1 * (1 + 1e-12); };
  auto clamp_y = [&](double y) { return std::clamp(sy(y), top, top + plot_h); };

  std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" + std::to_string(p.width) +
                  "\" height=\"" + fmt(height) + "\" viewBox=\"0 0 " + std::to_string(p.width) + " " + fmt(height) +
                  "\" role=\"img\" aria-label=\"" + html_escape(p.title) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  o += "<title>" + html_escape(p.title) + "</title>\n";
  for (std::size_t i = 0; i < title.size(); ++i)
    o += "<text x=\"" + fmt(left) + "\" y=\"" + fmt(18 + 16.0 * static_cast<double>(i)) + "\" font-size=\"13\" font-weight=\"bold\">" +
         html_escape(title[i]) + "</text>\n";
  o += "<rect x=\"" + fmt(left) + "\" y=\"" + fmt(top) + "\" width=\"" + fmt(plot_w) + "\" height=\"" + fmt(plot_h) +
       "\" fill=\"#fff\" stroke=\"#888\"/>\n";
  // Grid and tick labels.
  const double xstep = p.x_log ? 0 : nice_step(x0, x1), ystep = p.y_log ? 0 : nice_step(y0, y1);
  for (double t : axis_ticks(x0, x1, p.x_log)) {
    const std::string x = fmt(sx(t));
    o += "<path d=\"M" + x + " " + fmt(top) + "V" + fmt(top + plot_h) + "\" stroke=\"#e4e4e4\"/>\n";
    o += "<text x=\"" + x + "\" y=\"" + fmt(top + plot_h + 15) + "\" text-anchor=\"middle\">" +
         tick_markup(tick_label(t, p.x_log, xstep)) + "</text>\n";
  }
  for (double t : symlog ? symlog_ticks(sym) : axis_ticks(y0, y1, p.y_log)) {
    const std::string y = fmt(sy(t));
    const std::string label = !symlog ? tick_label(t, p.y_log, ystep) : t == 0 ? "0" : (t < 0 ? "−" : "") + tick_label(std::fabs(t), true, 0);
    o += "<path d=\"M" + fmt(left) + " " + y + "H" + fmt(left + plot_w) + "\" stroke=\"" + (symlog && t == 0 ? "#999" : "#e4e4e4") + "\"/>\n";
    o += "<text x=\"" + fmt(left - 5) + "\" y=\"" + fmt(sy(t) + 4) + "\" text-anchor=\"end\">" + tick_markup(label) + "</text>\n";
  }
  o += "<text x=\"" + fmt(left + plot_w / 2) + "\" y=\"" + fmt(top + plot_h + 34) + "\" text-anchor=\"middle\">" +
       html_escape(p.x_label) + "</text>\n";
  o += "<text transform=\"translate(14 " + fmt(top + plot_h / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
       html_escape(p.y_label) + "</text>\n";
  if (p.reference_y && y_showable(*p.reference_y))
    o += "<path d=\"M" + fmt(left) + " " + fmt(sy(*p.reference_y)) + "H" + fmt(left + plot_w) +
         "\" stroke=\"#444\" stroke-dasharray=\"6 4\"/>\n";
  // Error bars, then the series.
  for (const auto& e : p.error_bars) {
    if (!in_x(e.x)) continue;
    const std::string x = fmt(sx(e.x)), a = fmt(clamp_y(y_showable(e.lo) ? e.lo : y0)), b = fmt(clamp_y(e.hi));
    const std::string& color = e.color.empty() ? p.error_bar_color : e.color;
    o += "<path d=\"M" + x + " " + a + "V" + b + "M" + fmt(sx(e.x) - 3) + " " + a + "h6M" + fmt(sx(e.x) - 3) + " " + b +
         "h6\" stroke=\"" + color + "\" fill=\"none\"/>\n";
    if (e.mid && y_showable(*e.mid))
      o += "<circle cx=\"" + x + "\" cy=\"" + fmt(clamp_y(*e.mid)) + "\" r=\"2.5\" fill=\"" + color + "\"/>\n";
  }
  for (const auto& s : p.series) {
    std::string d;
    bool pen_down = false;
    for (const auto& [x, y] : s.points) {
      if (!in_x(x) || !y_showable(y)) {
        pen_down = false;
        continue;
      }
      d += (pen_down ? "L" : "M") + fmt(sx(x)) + " " + fmt(clamp_y(y));
      pen_down = true;
    }
    if (s.line && !d.empty())
      o += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + s.color + "\" stroke-width=\"1.6\"" +
           (s.dashed ? " stroke-dasharray=\"5 3\"" : "") + "/>\n";
    if (s.markers)
      for (const auto& [x, y] : s.points)
        if (in_x(x) && y_showable(y)) o += "<circle cx=\"" + fmt(sx(x)) + "\" cy=\"" + fmt(clamp_y(y)) + "\" r=\"2\" fill=\"" + s.color + "\"/>\n";
    for (std::size_t i : s.highlighted) {
      if (i >= s.points.size()) continue;
      const auto [x, y] = s.points[i];
      if (!in_x(x) || !y_showable(y)) continue;
      o += "<circle cx=\"" + fmt(sx(x)) + "\" cy=\"" + fmt(clamp_y(y)) + "\" r=\"4.5\" fill=\"none\" stroke=\"#d00\" stroke-width=\"1.5\"/>\n";
    }
  }
  // Legend, right of the plot area: a swatch, then the entry's lines.
  double ly = top + 6;
  const double lx = left + plot_w + 12;
  for (const auto& e : legend) {
    std::string sw = e.swatch;
    for (const auto& [key, value] : {std::pair<std::string, double>{"{x8}", lx + 8}, {"{x}", lx}, {"{y}", ly}})
      for (std::size_t at; (at = sw.find(key)) != std::string::npos;) sw.replace(at, key.size(), fmt(value));
    o += sw;
    for (std::size_t i = 0; i < e.lines.size(); ++i)
      o += "<text x=\"" + fmt(e.swatch.empty() ? lx : lx + 22) + "\" y=\"" + fmt(ly + 4 + 13.0 * static_cast<double>(i)) + "\">" +
           html_escape(e.lines[i]) + "</text>\n";
    ly += 16 + 13.0 * static_cast<double>(e.lines.size() - 1);
  }
  return o + "</svg>";
}

}  // namespace ttql
