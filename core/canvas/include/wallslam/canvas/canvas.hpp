#pragma once
// A top-down picture of a site in metres (north up), drawn with OpenCV.
// Header-only so that only code that draws pictures needs OpenCV.

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace wallslam::canvas {

class Canvas {
 public:
  // Covers [xmin, xmax] x [ymin, ymax] at `px_per_m`, with a margin in pixels.
  // A site too large for `px_per_m` (a diverged estimate, say) is drawn at
  // a smaller scale, at most kMaxSide pixels a side; a non-finite extent
  // falls back to a 10 m square.
  static constexpr double kMaxSide = 6000;
  Canvas(double xmin, double ymin, double xmax, double ymax, double px_per_m, int margin = 40,
         cv::Scalar background = {255, 255, 255})
      : margin_(margin) {
    if (!std::isfinite(xmin) || !std::isfinite(xmax) || !std::isfinite(ymin) || !std::isfinite(ymax) ||
        xmax <= xmin || ymax <= ymin) {
      xmin = ymin = -5;
      xmax = ymax = 5;
    }
    const double span = std::max(xmax - xmin, ymax - ymin);
    scale_ = std::min(px_per_m, kMaxSide / span);
    xmin_ = xmin;
    ymax_ = ymax;
    const int w = static_cast<int>(std::ceil((xmax - xmin) * scale_)) + 2 * margin;
    const int h = static_cast<int>(std::ceil((ymax - ymin) * scale_)) + 2 * margin;
    image_ = cv::Mat(h, w, CV_8UC3, background);
  }

  // Pixel of a point; far-off (or non-finite) points are pinned just
  // outside the picture, so that lines towards them are still clipped right.
  cv::Point px(double x, double y) const {
    auto pin = [](double v) { return std::isfinite(v) ? std::clamp(v, -1e5, 1e5) : -1e5; };
    return {static_cast<int>(std::lround(pin((x - xmin_) * scale_))) + margin_,
            static_cast<int>(std::lround(pin((ymax_ - y) * scale_))) + margin_};
  }
  cv::Point px(const Eigen::Vector2d& p) const { return px(p.x(), p.y()); }
  double scale() const { return scale_; }
  cv::Mat& image() { return image_; }

  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, cv::Scalar color, int thickness = 1) {
    cv::line(image_, px(a), px(b), color, thickness, cv::LINE_AA);
  }
  void dashed(const Eigen::Vector2d& a, const Eigen::Vector2d& b, cv::Scalar color, int thickness = 1,
              double dash_m = 1.0) {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(len / dash_m));
    for (int i = 0; i < n; i += 2) line(a + (b - a) * (double(i) / n), a + (b - a) * (double(i + 1) / n), color, thickness);
  }
  void polyline(const std::vector<Eigen::Vector2d>& pts, cv::Scalar color, int thickness = 1, bool closed = false) {
    std::vector<cv::Point> p;
    for (const auto& q : pts) p.push_back(px(q));
    cv::polylines(image_, p, closed, color, thickness, cv::LINE_AA);
  }
  void fill(const std::vector<Eigen::Vector2d>& pts, cv::Scalar color) {
    std::vector<cv::Point> p;
    for (const auto& q : pts) p.push_back(px(q));
    cv::fillPoly(image_, std::vector<std::vector<cv::Point>>{p}, color, cv::LINE_AA);
  }
  void dot(const Eigen::Vector2d& c, double radius_m, cv::Scalar color, int min_px = 1) {
    cv::circle(image_, px(c), std::max(min_px, static_cast<int>(radius_m * scale_)), color, cv::FILLED, cv::LINE_AA);
  }
  void text(const std::string& s, cv::Point at, cv::Scalar color = {0, 0, 0}, double size = 0.5) {
    cv::putText(image_, s, at, cv::FONT_HERSHEY_SIMPLEX, size, color, 1, cv::LINE_AA);
  }
  // A bar of a round length (1, 2, 5 x 10^k m) near the bottom-left corner.
  void scale_bar() {
    const double target_m = 120.0 / scale_;
    const double p10 = std::pow(10.0, std::floor(std::log10(target_m)));
    double len = p10;
    for (double f : {1.0, 2.0, 5.0, 10.0})
      if (f * p10 <= target_m) len = f * p10;
    const int x0 = margin_, y0 = image_.rows - margin_ / 2;
    const int x1 = x0 + static_cast<int>(len * scale_);
    cv::line(image_, {x0, y0}, {x1, y0}, {0, 0, 0}, 3);
    cv::line(image_, {x0, y0 - 5}, {x0, y0 + 5}, {0, 0, 0}, 2);
    cv::line(image_, {x1, y0 - 5}, {x1, y0 + 5}, {0, 0, 0}, 2);
    char label[32];
    std::snprintf(label, sizeof label, "%g m", len);
    text(label, {x1 + 8, y0 + 5});
  }
  bool write(const std::string& path) const { return cv::imwrite(path, image_); }

 private:
  double xmin_, ymax_, scale_;
  int margin_;
  cv::Mat image_;
};

}  // namespace wallslam::canvas
