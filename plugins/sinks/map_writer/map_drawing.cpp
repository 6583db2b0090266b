#include "map_drawing.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "wallslam/canvas/canvas.hpp"

namespace wallslam::sinks {

namespace {

struct Extent {
  double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  void grow(const Eigen::Vector2d& p) {
    xmin = std::min(xmin, p.x());
    ymin = std::min(ymin, p.y());
    xmax = std::max(xmax, p.x());
    ymax = std::max(ymax, p.y());
  }
  bool empty() const { return xmin > xmax; }
};

Extent extent_of(const MapScene& s) {
  Extent e;
  for (const auto& p : s.map.points) e.grow(p.xy);
  for (const auto& p : s.path) e.grow(p);
  for (const auto& p : s.truth) e.grow(p);
  for (const auto& [a, b] : s.survey) {
    e.grow(a);
    e.grow(b);
  }
  if (e.empty()) e.grow({0, 0});
  const double m = 5.0;
  e.xmin -= m;
  e.ymin -= m;
  e.xmax += m;
  e.ymax += m;
  return e;
}

// Semi-axes (2 sigma) and the angle of the major axis of a 2x2 covariance.
struct Ellipse {
  double a, b, angle;
};
Ellipse two_sigma(const Eigen::Matrix2d& c) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c);
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(0.0);
  const Eigen::Vector2d major = es.eigenvectors().col(1);
  return {2 * std::sqrt(ev(1)), 2 * std::sqrt(ev(0)), std::atan2(major.y(), major.x())};
}

const cv::Scalar kSurvey{170, 170, 170}, kTruth{0, 0, 0}, kPath{40, 40, 220}, kWall{20, 20, 20}, kReal{0, 140, 255};

}  // namespace

bool write_map_png(const MapScene& s, const std::string& file) {
  const Extent e = extent_of(s);
  canvas::Canvas canvas(e.xmin, e.ymin, e.xmax, e.ymax, s.px_per_m, 60);
  for (const auto& p : s.scan_points) {
    const cv::Point q = canvas.px(p);
    if (q.x >= 0 && q.y >= 0 && q.x < canvas.image().cols && q.y < canvas.image().rows)
      canvas.image().at<cv::Vec3b>(q) = cv::Vec3b(200, 160, 120);
  }
  for (const auto& [a, b] : s.survey) canvas.dashed(a, b, kSurvey, 2, 1.0);
  if (s.truth.size() > 1) canvas.polyline(s.truth, kTruth, 1);
  if (s.path.size() > 1) canvas.polyline(s.path, kPath, 1);
  for (const auto& w : s.map.walls) canvas.line(s.map.end(w, 0), s.map.end(w, 1), kWall, 2);
  for (const auto& w : s.map.walls)
    for (int k = 0; k < 2; ++k)
      if (w.end_real[k]) canvas.dot(s.map.end(w, k), 0.25, kReal, 2);
  for (const auto& p : s.map.points) {
    if (p.landmark) canvas.dot(p.xy, 0.3, {0, 120, 0}, 3);
    if (!s.covariance) continue;
    const Ellipse el = two_sigma(p.cov);
    cv::ellipse(canvas.image(), canvas.px(p.xy),
                cv::Size(std::max(1, int(el.a * canvas.scale())), std::max(1, int(el.b * canvas.scale()))),
                -el.angle * 180 / M_PI, 0, 360, {200, 120, 0}, 1, cv::LINE_AA);
  }
  int y = 20;
  auto legend = [&](const std::string& text, cv::Scalar color) {
    cv::line(canvas.image(), {10, y - 5}, {40, y - 5}, color, 3);
    canvas.text(text, {48, y});
    y += 20;
  };
  legend("map walls", kWall);
  if (!s.path.empty()) legend("estimated path", kPath);
  if (!s.truth.empty()) legend("true path", kTruth);
  if (!s.survey.empty()) legend("survey walls", kSurvey);
  if (!s.scan_points.empty()) legend("laser points", {200, 160, 120});
  canvas.scale_bar();
  return canvas.write(file);
}

bool write_map_svg(const MapScene& s, const std::string& file) {
  const Extent e = extent_of(s);
  const double k = s.px_per_m;
  const double w = (e.xmax - e.xmin) * k, h = (e.ymax - e.ymin) * k;
  auto X = [&](double x) { return (x - e.xmin) * k; };
  auto Y = [&](double y) { return (e.ymax - y) * k; };
  std::ofstream out(file);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.1f %.1f\">\n",
                w, h, w, h);
  out << buf << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  auto segment = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const char* style) {
    std::snprintf(buf, sizeof buf, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" %s/>\n", X(a.x()), Y(a.y()),
                  X(b.x()), Y(b.y()), style);
    out << buf;
  };
  auto polyline = [&](const std::vector<Eigen::Vector2d>& pts, const char* style) {
    if (pts.size() < 2) return;
    out << "<polyline fill=\"none\" " << style << " points=\"";
    for (const auto& p : pts) {
      std::snprintf(buf, sizeof buf, "%.2f,%.2f ", X(p.x()), Y(p.y()));
      out << buf;
    }
    out << "\"/>\n";
  };
  out << "<g id=\"survey\">\n";
  for (const auto& [a, b] : s.survey) segment(a, b, "stroke=\"#aaaaaa\" stroke-width=\"2\" stroke-dasharray=\"4,4\"");
  out << "</g>\n<g id=\"true_path\">\n";
  polyline(s.truth, "stroke=\"black\" stroke-width=\"1\"");
  out << "</g>\n<g id=\"path\">\n";
  polyline(s.path, "stroke=\"#dc2828\" stroke-width=\"1\"");
  out << "</g>\n<g id=\"walls\">\n";
  for (const auto& wl : s.map.walls) segment(s.map.end(wl, 0), s.map.end(wl, 1), "stroke=\"#141414\" stroke-width=\"2\"");
  for (const auto& wl : s.map.walls)
    for (int i = 0; i < 2; ++i)
      if (wl.end_real[i]) {
        const auto p = s.map.end(wl, i);
        std::snprintf(buf, sizeof buf, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"2\" fill=\"#ff8c00\"/>\n", X(p.x()), Y(p.y()));
        out << buf;
      }
  out << "</g>\n";
  // Scale bar: 20 m, or 10 % of the width.
  const double bar = std::max(1.0, std::round((e.xmax - e.xmin) * 0.1));
  std::snprintf(buf, sizeof buf,
                "<g id=\"scale\"><line x1=\"20\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"3\"/>"
                "<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"12\">%g m</text></g>\n",
                h - 15, 20 + bar * k, h - 15, 28 + bar * k, h - 11, bar);
  out << buf << "</svg>\n";
  out.close();
  return !out.fail();
}

}  // namespace wallslam::sinks
