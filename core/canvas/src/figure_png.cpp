// A Figure as pixels (OpenCV), anti-aliased, at sub-pixel precision.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "wallslam/canvas/figure.hpp"

namespace wallslam::canvas {

namespace {

constexpr int kShift = 4;  // OpenCV's fixed-point bits
constexpr double kOne = 1 << kShift;

cv::Scalar bgr(Colour c) { return {double(c.b), double(c.g), double(c.r)}; }
cv::Point fixed(cv::Point2d p) { return {int(std::lround(p.x * kOne)), int(std::lround(p.y * kOne))}; }
int thickness(double w) { return std::max(1, int(std::lround(w))); }

// On and off lengths (px) of a dash pattern; {0, 0} is solid.
std::pair<double, double> pattern(const Stroke& s) {
  switch (s.dash) {
    case Dash::Dashed: return {7 + 2 * s.width_px, 4 + 2 * s.width_px};
    case Dash::Dotted: return {1, 3 + 2 * s.width_px};
    default: return {0, 0};
  }
}

class Painter {
 public:
  Painter(cv::Mat& img, const Figure::Layout& l) : img_(img), l_(l) {}

  // A polyline in pixels, dashed by walking its length.
  void path(const std::vector<cv::Point2d>& p, const Stroke& s) {
    if (p.size() < 2) return;
    const auto [on, off] = pattern(s);
    if (on == 0) {
      std::vector<cv::Point> q;
      for (const auto& v : p) q.push_back(fixed(v));
      cv::polylines(img_, q, false, bgr(s.colour), thickness(s.width_px), cv::LINE_AA, kShift);
      return;
    }
    double phase = 0;  // distance into the current on+off period
    for (std::size_t i = 1; i < p.size(); ++i) {
      const cv::Point2d d = p[i] - p[i - 1];
      const double len = std::hypot(d.x, d.y);
      double t = 0;
      while (t < len) {
        const bool drawing = phase < on;
        const double step = std::min(len - t, drawing ? on - phase : on + off - phase);
        if (drawing)
          cv::line(img_, fixed(p[i - 1] + d * (t / len)), fixed(p[i - 1] + d * ((t + step) / len)), bgr(s.colour),
                   thickness(s.width_px), cv::LINE_AA, kShift);
        t += step;
        phase = std::fmod(phase + step, on + off);
      }
    }
  }

  void item(const Figure::Item& it) {
    using K = Figure::Item;
    switch (it.kind) {
      case K::Polyline: {
        std::vector<cv::Point2d> p;
        for (const auto& v : it.pts) p.push_back(l_.px(v));
        if (it.closed) p.push_back(p.front());
        path(p, it.stroke);
        break;
      }
      case K::Segments:
        for (std::size_t i = 0; i + 1 < it.pts.size(); i += 2) path({l_.px(it.pts[i]), l_.px(it.pts[i + 1])}, it.stroke);
        break;
      case K::Marks:
        for (const auto& c : it.pts) mark(l_.px(c), it.mark);
        break;
      case K::Points:
        for (const auto& v : it.pts) {
          const cv::Point2d q = l_.px(v);
          cv::rectangle(img_, cv::Point(int(q.x), int(q.y)), cv::Point(int(q.x) + 1, int(q.y) + 1), bgr(it.fill),
                        cv::FILLED);
        }
        break;
      case K::Polygon: {
        std::vector<cv::Point> q;
        std::vector<cv::Point2d> p;
        for (const auto& v : it.pts) {
          p.push_back(l_.px(v));
          q.push_back(fixed(p.back()));
        }
        cv::fillPoly(img_, std::vector<std::vector<cv::Point>>{q}, bgr(it.fill), cv::LINE_AA, kShift);
        if (it.has_edge) {
          p.push_back(p.front());
          path(p, it.stroke);
        }
        break;
      }
      case K::Ellipse: {
        const cv::Point2d c = l_.px(it.pts.front());
        cv::ellipse(img_, cv::RotatedRect(cv::Point2f(c), cv::Size2f(float(2 * it.a * l_.scale), float(2 * it.b * l_.scale)),
                                          float(-it.angle * 180 / M_PI)),
                    bgr(it.stroke.colour), thickness(it.stroke.width_px), cv::LINE_AA);
        break;
      }
      case K::Label:
        cv::putText(img_, it.text, cv::Point(l_.px(it.pts.front())), cv::FONT_HERSHEY_SIMPLEX, kTextFont, bgr(it.fill), 1,
                    cv::LINE_AA);
        break;
      case K::Raster: raster(it); break;
    }
  }

  void mark(cv::Point2d c, const Mark& m) {
    const double r = std::max(m.min_px, m.radius_m * l_.scale);
    cv::circle(img_, fixed(c), int(std::lround(r * kOne)), bgr(m.colour), m.ring ? 2 : cv::FILLED, cv::LINE_AA, kShift);
  }

  void raster(const Figure::Item& it) {
    const cv::Point2d a = l_.px({it.box[0], it.box[3]}), b = l_.px({it.box[2], it.box[1]});
    const cv::Rect target(cv::Point(int(std::lround(a.x)), int(std::lround(a.y))),
                          cv::Point(int(std::lround(b.x)), int(std::lround(b.y))));
    if (target.width <= 0 || target.height <= 0) return;
    cv::Mat scaled;
    cv::resize(it.image, scaled, target.size(), 0, 0, cv::INTER_NEAREST);
    const cv::Rect inside = target & cv::Rect(0, 0, img_.cols, img_.rows);
    if (inside.area() == 0) return;
    scaled(cv::Rect(inside.tl() - target.tl(), inside.size())).copyTo(img_(inside));
  }

 private:
  cv::Mat& img_;
  const Figure::Layout& l_;
};

void text(cv::Mat& img, const std::string& s, cv::Point at, double font, Colour c = style::kBlack, int weight = 1) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, font, bgr(c), weight, cv::LINE_AA);
}

void legend_sample(cv::Mat& img, const Figure::Item& s, cv::Point at) {
  using K = Figure::Item;
  const cv::Point2d mid(at.x + 14, at.y + 10);
  Figure::Layout unit;  // the sample is drawn in pixels
  Painter p(img, unit);
  switch (s.kind) {
    case K::Marks: p.mark(mid, {s.mark.colour, 0, std::min(6.0, std::max(3.0, s.mark.min_px)), s.mark.ring}); break;
    case K::Points:
      for (int k = -1; k <= 1; ++k)
        cv::rectangle(img, cv::Point(int(mid.x) + 6 * k, int(mid.y) + 2 * k), cv::Point(int(mid.x) + 6 * k + 1, int(mid.y) + 2 * k + 1),
                      bgr(s.fill), cv::FILLED);
      break;
    case K::Polygon:
      cv::rectangle(img, cv::Point(at.x + 2, at.y + 4), cv::Point(at.x + 26, at.y + 16), bgr(s.fill), cv::FILLED);
      if (s.has_edge) cv::rectangle(img, cv::Point(at.x + 2, at.y + 4), cv::Point(at.x + 26, at.y + 16), bgr(s.stroke.colour), 1);
      break;
    case K::Ellipse:
      cv::ellipse(img, cv::Point(mid), cv::Size(12, 5), 0, 0, 360, bgr(s.stroke.colour), thickness(s.stroke.width_px), cv::LINE_AA);
      break;
    default: p.path({{double(at.x), mid.y}, {double(at.x + 28), mid.y}}, s.stroke); break;
  }
}

void scale_bar(cv::Mat& img, const Figure::Layout& l) {
  const double len = l.scale_bar_m();
  const int x0 = l.drawing_x, y0 = l.bottom_y + 16, x1 = x0 + int(std::lround(len * l.scale));
  cv::line(img, {x0, y0}, {x1, y0}, {0, 0, 0}, 3);
  cv::line(img, {x0, y0 - 5}, {x0, y0 + 5}, {0, 0, 0}, 2);
  cv::line(img, {x1, y0 - 5}, {x1, y0 + 5}, {0, 0, 0}, 2);
  char label[32];
  std::snprintf(label, sizeof label, "%g m", len);
  text(img, label, {x1 + 8, y0 + 5}, kTextFont);
}

void draw_colour_bar(cv::Mat& img, const Figure::Layout& l, const Figure::ColourBar& b) {
  char lo[32], hi[32];
  std::snprintf(lo, sizeof lo, "%.1f", b.lo);
  std::snprintf(hi, sizeof hi, "%.1f %s", b.hi, b.unit.c_str());
  const int w = 160, x1 = l.width - 12 - text_width(hi, kTextFont) - 6, x0 = x1 - w, y = l.bottom_y + 10;
  for (int i = 0; i < w; ++i) cv::line(img, {x0 + i, y}, {x0 + i, y + 12}, bgr(b.colour_of(double(i) / (w - 1))));
  cv::rectangle(img, {x0, y}, {x1, y + 12}, {0, 0, 0}, 1);
  text(img, lo, {x0 - text_width(lo, kTextFont) - 6, y + 11}, kTextFont);
  text(img, hi, {x1 + 6, y + 11}, kTextFont);
}

}  // namespace

cv::Mat Figure::render() const {
  const Layout l = layout();
  cv::Mat img(l.height, l.width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, title_, {12, 22}, kTitleFont, style::kBlack, 2);
  if (!subtitle_.empty()) text(img, subtitle_, {12, 42}, kTextFont, {80, 80, 80});
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    legend_sample(img, legend_[i].sample, l.legend_at[i]);
    text(img, legend_[i].label, l.legend_at[i] + cv::Point(34, 14), kTextFont);
  }
  // The drawing is clipped to its own rectangle.
  const cv::Rect drawing(l.drawing_x, l.drawing_y, l.drawing_w, l.drawing_h);
  cv::Mat area = img(drawing & cv::Rect(0, 0, img.cols, img.rows));
  Layout local = l;
  local.drawing_x = 0;
  local.drawing_y = 0;
  Painter painter(area, local);
  for (const auto& it : items_) painter.item(it);
  cv::rectangle(img, drawing.tl() - cv::Point(1, 1), drawing.br(), {190, 190, 190}, 1);
  scale_bar(img, l);
  if (bar_) draw_colour_bar(img, l, *bar_);
  return img;
}

bool Figure::write_png(const std::string& file) const { return cv::imwrite(file, render()); }

}  // namespace wallslam::canvas
