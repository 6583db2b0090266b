#include "report_charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "report_html.hpp"

namespace wallslam::app {

namespace {

constexpr double kW = 520, kH = 280, kLeft = 62, kRight = 16, kTop = 30, kBottom = 46;
constexpr const char* kInk = "#0072b2";

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

// About five round ticks (1, 2, 5 x 10^k apart, at least `min_step`)
// covering [lo, hi].
std::vector<double> ticks(double lo, double hi, double min_step = 0) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / 5, p10 = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p10;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * p10 >= raw) {
      step = f * p10;
      break;
    }
  step = std::max(step, min_step);
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) t.push_back(v);
  return t;
}

struct Axes {
  double x0, x1, y0, y1;
  double y_step = 0;  // smallest y tick step (1: counts)
  double px(double x) const { return kLeft + (x - x0) / (x1 - x0) * (kW - kLeft - kRight); }
  double py(double y) const { return kH - kBottom - (y - y0) / (y1 - y0) * (kH - kTop - kBottom); }
};

std::string frame(const Axes& a, const std::string& title, const std::string& x_label, const std::string& y_label) {
  std::ostringstream out;
  out << "<svg class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kW << "\" height=\"" << kH
      << "\" viewBox=\"0 0 " << kW << " " << kH << "\" font-family=\"sans-serif\" font-size=\"11\">"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>"
      << "<text x=\"" << kLeft << "\" y=\"18\" font-size=\"13\" font-weight=\"bold\">" << html_escaped(title) << "</text>";
  for (double t : ticks(a.x0, a.x1))
    out << "<line x1=\"" << num(a.px(t)) << "\" x2=\"" << num(a.px(t)) << "\" y1=\"" << kTop << "\" y2=\"" << kH - kBottom
        << "\" stroke=\"#eee\"/><text x=\"" << num(a.px(t)) << "\" y=\"" << kH - kBottom + 14
        << "\" text-anchor=\"middle\">" << tick_label(t) << "</text>";
  for (double t : ticks(a.y0, a.y1, a.y_step))
    out << "<line x1=\"" << kLeft << "\" x2=\"" << kW - kRight << "\" y1=\"" << num(a.py(t)) << "\" y2=\"" << num(a.py(t))
        << "\" stroke=\"#eee\"/><text x=\"" << kLeft - 6 << "\" y=\"" << num(a.py(t) + 4) << "\" text-anchor=\"end\">"
        << tick_label(t) << "</text>";
  out << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kW - kLeft - kRight << "\" height=\""
      << kH - kTop - kBottom << "\" fill=\"none\" stroke=\"#999\"/>"
      << "<text x=\"" << (kLeft + kW - kRight) / 2 << "\" y=\"" << kH - 10 << "\" text-anchor=\"middle\">"
      << html_escaped(x_label) << "</text>"
      << "<text transform=\"translate(14 " << (kTop + kH - kBottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << html_escaped(y_label) << "</text>";
  return out.str();
}

}  // namespace

std::string line_chart_svg(const std::vector<double>& x, const std::vector<double>& y, const std::string& title,
                           const std::string& x_label, const std::string& y_label) {
  Axes a{0, 1, 0, 1};
  if (!x.empty()) {
    a.x0 = *std::min_element(x.begin(), x.end());
    a.x1 = *std::max_element(x.begin(), x.end());
    a.y1 = *std::max_element(y.begin(), y.end());
    a.y0 = std::min(0.0, *std::min_element(y.begin(), y.end()));
  }
  if (!(a.x1 > a.x0)) a.x1 = a.x0 + 1;
  if (!(a.y1 > a.y0)) a.y1 = a.y0 + 1;
  a.y1 += (a.y1 - a.y0) * 0.05;
  std::string out = frame(a, title, x_label, y_label) + "<polyline fill=\"none\" stroke=\"" + kInk +
                    "\" stroke-width=\"1.5\" points=\"";
  // At most about two points per pixel column.
  const std::size_t every = std::max<std::size_t>(1, x.size() / 1000);
  for (std::size_t i = 0; i < x.size() && i < y.size(); i += every) out += num(a.px(x[i])) + "," + num(a.py(y[i])) + " ";
  return out + "\"/></svg>";
}

std::string histogram_svg(const std::vector<double>& values, const std::string& title, const std::string& x_label) {
  std::vector<double> v;
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  double lo = v.empty() ? 0 : *std::min_element(v.begin(), v.end());
  double hi = v.empty() ? 1 : *std::max_element(v.begin(), v.end());
  if (!(hi > lo)) lo -= 0.5, hi += 0.5;
  const std::vector<double> t = ticks(lo, hi);
  const double width = t.size() > 1 ? (t[1] - t[0]) / 2 : (hi - lo) / 10;
  const double start = std::floor(lo / width) * width;
  const int bins = std::max(1, static_cast<int>(std::floor((hi - start) / width)) + 1);
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (double x : v) ++count[static_cast<std::size_t>(std::clamp(static_cast<int>((x - start) / width), 0, bins - 1))];
  const int most = count.empty() ? 1 : std::max(1, *std::max_element(count.begin(), count.end()));
  const Axes a{start, start + bins * width, 0, most * 1.1, 1.0};
  std::string out = frame(a, title, x_label, "runs");
  for (int b = 0; b < bins; ++b) {
    const double x0 = a.px(start + b * width), x1 = a.px(start + (b + 1) * width), y = a.py(count[std::size_t(b)]);
    out += "<rect x=\"" + num(x0 + 1) + "\" y=\"" + num(y) + "\" width=\"" + num(std::max(1.0, x1 - x0 - 2)) +
           "\" height=\"" + num(a.py(0) - y) + "\" fill=\"" + kInk + "\"><title>" + std::to_string(count[std::size_t(b)]) +
           " runs</title></rect>";
  }
  return out + "</svg>";
}

}  // namespace wallslam::app
