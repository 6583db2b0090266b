#include "wallslam/canvas/figure.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace wallslam::canvas {

namespace {
constexpr int kMargin = 12;
constexpr int kLegendRow = 20, kLegendSample = 34, kLegendGap = 16;
constexpr int kBottomBand = 34;
}  // namespace

int text_width(const std::string& s, double font) {
  int baseline = 0;
  return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline).width;
}

Figure::Figure(std::string title, std::string subtitle) : title_(std::move(title)), subtitle_(std::move(subtitle)) {}

void Figure::set_extent(double xmin, double ymin, double xmax, double ymax) {
  extent_ = std::array<double, 4>{xmin, ymin, xmax, ymax};
}

void Figure::grow(const Eigen::Vector2d& p) {
  if (!p.allFinite()) return;
  drawn_[0] = std::min(drawn_[0], p.x());
  drawn_[1] = std::min(drawn_[1], p.y());
  drawn_[2] = std::max(drawn_[2], p.x());
  drawn_[3] = std::max(drawn_[3], p.y());
}

// The item drawn last, its points in the extent, its legend entry made
// (once per label).
void Figure::add(Item item, const std::string& legend) {
  for (const auto& p : item.pts) grow(p);
  item.layer = legend;
  if (!legend.empty() && std::none_of(legend_.begin(), legend_.end(), [&](const LegendEntry& e) { return e.label == legend; })) {
    LegendEntry e;
    e.label = legend;
    e.sample = item;
    e.sample.pts.clear();
    legend_.push_back(std::move(e));
  }
  items_.push_back(std::move(item));
}

void Figure::polyline(std::vector<Eigen::Vector2d> pts, Stroke stroke, const std::string& legend, bool closed) {
  if (pts.size() < 2) return;
  Item i{Item::Polyline};
  i.pts = std::move(pts);
  i.stroke = stroke;
  i.closed = closed;
  add(std::move(i), legend);
}

void Figure::segments(std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segs, Stroke stroke,
                      const std::string& legend) {
  if (segs.empty()) return;
  Item i{Item::Segments};
  for (const auto& [a, b] : segs) {
    i.pts.push_back(a);
    i.pts.push_back(b);
  }
  i.stroke = stroke;
  add(std::move(i), legend);
}

void Figure::marks(std::vector<Eigen::Vector2d> centres, Mark mark, const std::string& legend) {
  if (centres.empty()) return;
  Item i{Item::Marks};
  i.pts = std::move(centres);
  i.mark = mark;
  add(std::move(i), legend);
}

void Figure::points(std::vector<Eigen::Vector2d> pts, Colour colour, const std::string& legend) {
  if (pts.empty()) return;
  Item i{Item::Points};
  i.pts = std::move(pts);
  i.fill = colour;
  add(std::move(i), legend);
}

void Figure::polygon(std::vector<Eigen::Vector2d> outline, Colour fill, std::optional<Stroke> edge,
                     const std::string& legend) {
  if (outline.size() < 3) return;
  Item i{Item::Polygon};
  i.pts = std::move(outline);
  i.fill = fill;
  i.has_edge = edge.has_value();
  if (edge) i.stroke = *edge;
  add(std::move(i), legend);
}

void Figure::ellipse(const Eigen::Vector2d& centre, double a, double b, double angle, Stroke stroke,
                     const std::string& legend) {
  if (!centre.allFinite() || !std::isfinite(a) || !std::isfinite(b)) return;
  Item i{Item::Ellipse};
  i.pts = {centre};
  i.a = a;
  i.b = b;
  i.angle = angle;
  i.stroke = stroke;
  add(std::move(i), legend);
}

void Figure::label(const Eigen::Vector2d& at, std::string text, Colour colour) {
  Item i{Item::Label};
  i.pts = {at};
  i.text = std::move(text);
  i.fill = colour;
  items_.push_back(std::move(i));
}

void Figure::raster(cv::Mat bgr, double xmin, double ymin, double xmax, double ymax) {
  if (bgr.empty() || !(xmax > xmin) || !(ymax > ymin)) return;
  grow({xmin, ymin});
  grow({xmax, ymax});
  Item i{Item::Raster};
  i.image = std::move(bgr);
  i.box = {xmin, ymin, xmax, ymax};
  items_.push_back(std::move(i));
}

void Figure::colour_bar(double lo, double hi, std::string unit, std::function<Colour(double)> colour_of) {
  bar_ = ColourBar{lo, hi, std::move(unit), std::move(colour_of)};
}

cv::Point2d Figure::Layout::px(const Eigen::Vector2d& p) const {
  auto pin = [](double v) { return std::isfinite(v) ? std::clamp(v, -1e5, 1e5) : -1e5; };
  return {drawing_x + pin((p.x() - xmin) * scale), drawing_y + pin((ymax - p.y()) * scale)};
}

double Figure::Layout::scale_bar_m() const {
  const double target_m = 120.0 / scale;
  const double p10 = std::pow(10.0, std::floor(std::log10(target_m)));
  double len = p10;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * p10 <= target_m) len = f * p10;
  return len;
}

Figure::Layout Figure::layout() const {
  std::array<double, 4> e = extent_.value_or(std::array<double, 4>{drawn_[0] - pad_m_, drawn_[1] - pad_m_,
                                                                    drawn_[2] + pad_m_, drawn_[3] + pad_m_});
  if (!(e[2] > e[0]) || !(e[3] > e[1]) || !std::isfinite(e[2] - e[0]) || !std::isfinite(e[3] - e[1]) ||
      e[2] - e[0] > 1e300)
    e = {-5, -5, 5, 5};
  Layout l;
  const double span_x = e[2] - e[0], span_y = e[3] - e[1];
  l.scale = std::max(px_per_m_, kMinDrawingPx / span_x);
  l.scale = std::min(l.scale, kMaxSidePx / std::max(span_x, span_y));
  l.xmin = e[0];
  l.ymax = e[3];
  const int drawing_w = l.drawing_w = static_cast<int>(std::ceil(span_x * l.scale));
  l.drawing_h = static_cast<int>(std::ceil(span_y * l.scale));
  int heading_w = text_width(title_, kTitleFont) + 8;
  if (!subtitle_.empty()) heading_w = std::max(heading_w, text_width(subtitle_, kTextFont));
  l.width = std::max(drawing_w, heading_w) + 2 * kMargin;
  l.drawing_x = kMargin + (l.width - 2 * kMargin - drawing_w) / 2;

  l.title_h = subtitle_.empty() ? 32 : 52;
  l.legend_y = l.title_h;
  int x = kMargin, rows = legend_.empty() ? 0 : 1;
  for (const auto& entry : legend_) {
    const int w = kLegendSample + text_width(entry.label, kTextFont) + kLegendGap;
    if (x + w > l.width - kMargin && x > kMargin) {
      x = kMargin;
      ++rows;
    }
    l.legend_at.emplace_back(x, l.legend_y + (rows - 1) * kLegendRow);
    x += w;
  }
  l.legend_h = rows * kLegendRow + (rows ? 6 : 0);
  l.drawing_y = l.legend_y + l.legend_h;
  l.bottom_y = l.drawing_y + l.drawing_h + 4;
  l.height = l.bottom_y + kBottomBand;
  return l;
}

}  // namespace wallslam::canvas
