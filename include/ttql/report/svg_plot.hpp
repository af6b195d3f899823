// Small, dependency-free SVG line plots for the reviewer's report: linear and logarithmic
// axes, lines, markers, error bars and a reference line. Pictures only: plotted values are
// doubles, and no verdict is ever read off a plot.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace ttql {

// Maps the domain [domain_lo, domain_hi] onto the pixel range [range_lo, range_hi] (which may
// be reversed, as for a y axis), linearly or in log10. Precondition: domain_lo < domain_hi,
// and both > 0 for a log scale.
// With log and linthresh > 0 the scale is symmetric-logarithmic: linear for |v| <= linthresh,
// logarithmic in |v| beyond (one unit per decade, sign kept), so that values <= 0 have a place
// (f(v) = v / t for |v| <= t, sign(v) (1 + log10(|v| / t)) beyond; t = linthresh).
struct Scale {
  double domain_lo, domain_hi, range_lo, range_hi;
  bool log = false;
  double linthresh = 0;
  // Precondition for a log scale without linthresh: v > 0.
  double operator()(double v) const;
};

// The symmetric-log axis of `values` (non-finite ones ignored): t = the largest power of ten at
// most the smallest nonzero |v| (1 if none), the domain from -10^k below the most negative value
// (0 if none is negative) to 10^k above the largest (t if none is positive).
struct SymlogAxis {
  double lo, hi, linthresh;
};
SymlogAxis symlog_axis(const std::vector<double>& values);

// Its ticks: 0 and ±t·10^k inside [lo, hi] (every other decade when a side has more than 6).
std::vector<double> symlog_ticks(const SymlogAxis& axis);

// The width in pixels a sans-serif text of `font_size` takes at most, estimated from its
// characters (0.62 em for most, 0.75 em for capitals, 0.95 em for M, W, m, w and wide signs),
// and `text` broken at spaces into lines of at most `width` pixels by that estimate (a word
// wider than that is a line of its own).
double estimated_text_width(const std::string& text, double font_size);
std::vector<std::string> wrap_text(const std::string& text, double width, double font_size);

// The domain a plot of `values` needs: on a log axis the enclosing powers of ten (one decade
// at least), on a linear axis nice_ticks' end points around the values. Values that the axis
// cannot show (<= 0 on a log axis, non-finite) are ignored; with none left, [1, 10] or [0, 1].
std::pair<double, double> axis_domain(const std::vector<double>& values, bool log);

// Tick positions in [lo, hi]: on a log axis every power of ten (every other one when there
// are more than 8), on a linear axis multiples of 1, 2 or 5 times a power of ten, 4 to 11 of them.
std::vector<double> axis_ticks(double lo, double hi, bool log);

// A tick's label: "0.2", "1", "100", and "10^4" for powers of ten beyond 10^3 or below 10^-2
// on a log axis.
std::string tick_label(double v, bool log, double step);

struct PlotSeries {
  std::string name;
  std::string color;                              // a CSS colour, e.g. "#0072b2"
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in this order
  bool line = true;                               // join the points
  bool markers = false;                           // a dot at each point
  bool dashed = false;
  std::vector<std::size_t> highlighted;           // indices of points drawn as red rings
};

struct ErrorBar {
  double x, lo, hi;
  std::optional<double> mid;  // a dot, if known
  std::string color;          // "" for the plot's error_bar_color
};

struct Plot {
  std::string title, x_label, y_label;
  bool x_log = false, y_log = false;
  std::optional<std::pair<double, double>> x_domain, y_domain;  // default: axis_domain of the data
  std::vector<PlotSeries> series;
  std::vector<ErrorBar> error_bars;   // drawn in their colour, else error_bar_color
  std::string error_bar_color = "#0072b2";
  std::optional<double> reference_y;  // a dashed horizontal line, e.g. ratio 1 or delta
  std::string reference_label;
  std::string highlight_label;        // legend entry for highlighted points, if any
  int width = 720, height = 360;  // the legend takes the right 230 pixels
};

// The SVG element (no XML declaration, no blank line, so that Markdown keeps it as one
// HTML block). Every text is escaped; the colours are used as given. A log y axis whose values
// include some <= 0 is drawn symmetric-log (symlog_axis, y_domain ignored) with a legend line
// saying so, so that every value is drawn where it is. The title and the legend's texts are
// wrapped (wrap_text) and the height grows to hold them: by estimated_text_width, no text
// reaches outside the viewBox.
std::string render_svg(const Plot& plot);

// A colour for series i of n: the Okabe-Ito palette for n <= 7, an even hue ramp beyond.
std::string series_color(std::size_t i, std::size_t n);

}  // namespace ttql
