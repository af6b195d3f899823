// The tests' own check that an SVG's texts stay inside its viewBox: every <text> element's
// extent, estimated from its characters, its font size and weight, its anchor and its
// transform, must lie within [0, W] x [0, H]. The estimate: per character 0.62 em, capitals
// 0.75 em, M W m w @ % and any non-ASCII character 0.95 em, bold a tenth wider; from 0.8 em
// above the baseline to 0.25 em below it.
#pragma once
#include <regex>
#include <string>
#include <vector>

namespace test {

inline std::string svg_attribute(const std::string& tag, const std::string& name) {
  std::smatch m;
  if (std::regex_search(tag, m, std::regex("\\s" + name + "=\"([^\"]*)\""))) return m[1];
  return "";
}

inline double text_em(const std::string& text) {
  double em = 0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;
    if (c >= 0x80 || std::string("MWmw@%").find(static_cast<char>(c)) != std::string::npos) em += 0.95;
    else if (c >= 'A' && c <= 'Z') em += 0.75;
    else em += 0.62;
  }
  return em;
}

// One line per text that reaches outside the viewBox (its text and its estimated box); empty if none.
inline std::vector<std::string> texts_outside_viewbox(const std::string& svg) {
  std::vector<std::string> out;
  std::smatch m;
  if (!std::regex_search(svg, m, std::regex("<svg [^>]*viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\""))) return {"no viewBox"};
  const double width = std::stod(m[1]), height = std::stod(m[2]);
  const std::regex text_re("<text([^>]*)>([\\s\\S]*?)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text_re); it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[1];
    std::string content = std::regex_replace(std::string((*it)[2]), std::regex("<[^>]*>"), "");
    for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
             {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}})
      for (std::size_t at; (at = content.find(entity)) != std::string::npos;) content.replace(at, entity.size(), c);
    const std::string size_text = svg_attribute(tag, "font-size");
    const double size = size_text.empty() ? 11 : std::stod(size_text);
    const double w = text_em(content) * size * (svg_attribute(tag, "font-weight") == "bold" ? 1.1 : 1.0);
    const std::string anchor = svg_attribute(tag, "text-anchor");
    const double before = anchor == "middle" ? w / 2 : anchor == "end" ? w : 0;  // along the text, before its x
    double x0, x1, y0, y1;
    std::smatch t;
    const std::string transform = svg_attribute(tag, "transform");
    if (std::regex_match(transform, t, std::regex("translate\\(([-0-9.]+) ([-0-9.]+)\\) rotate\\(-90\\)"))) {
      const double tx = std::stod(t[1]), ty = std::stod(t[2]);  // the text runs upwards from (tx, ty)
      x0 = tx - 0.8 * size, x1 = tx + 0.25 * size, y0 = ty - (w - before), y1 = ty + before;
    } else if (transform.empty()) {
      const double x = std::stod(svg_attribute(tag, "x")), y = std::stod(svg_attribute(tag, "y"));
      x0 = x - before, x1 = x - before + w, y0 = y - 0.8 * size, y1 = y + 0.25 * size;
    } else {
      out.push_back("a transform this check does not know: " + transform);
      continue;
    }
    if (x0 < 0 || y0 < 0 || x1 > width || y1 > height)
      out.push_back("'" + content + "': [" + std::to_string(x0) + ", " + std::to_string(x1) + "] x [" + std::to_string(y0) + ", " +
                    std::to_string(y1) + "] outside 0 0 " + std::to_string(width) + " " + std::to_string(height));
  }
  return out;
}

}  // namespace test
