#pragma once
// A picture of a site in metres (north up) described once and written both
// as a PNG (OpenCV) and as an SVG, laid out the same way: a title band (what,
// and which run), a legend band whose entries are made from the layers
// themselves, the drawing, and a bottom band with a scale bar (and a colour
// bar when the figure has one). Layers are drawn in the order they are added,
// so the truth added first lies under the estimate added after it.

#include <opencv2/core.hpp>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace wallslam::canvas {

struct Colour {
  unsigned char r = 0, g = 0, b = 0;
};
enum class Dash { Solid, Dashed, Dotted };
struct Stroke {
  Colour colour;
  double width_px = 1;
  Dash dash = Dash::Solid;
};
// A disc of `radius_m` (at least `min_px` pixels), filled, or only its
// outline (`ring`).
struct Mark {
  Colour colour;
  double radius_m = 0;
  double min_px = 2;
  bool ring = false;
};

// The one drawing style of every picture: the same thing is drawn the same
// way everywhere (a colour-blind-safe palette; where two entries could be
// confused they also differ in line style or width).
namespace style {
constexpr Colour kBlack{0, 0, 0}, kGrey{150, 150, 150}, kLightGrey{200, 200, 200}, kOrange{230, 159, 0},
    kSky{86, 180, 233}, kGreen{0, 158, 115}, kBlue{0, 114, 178}, kVermillion{213, 94, 0}, kPurple{204, 121, 167};
inline Stroke truth() { return {kGrey, 4, Dash::Solid}; }        // broad and pale, under the estimate
inline Stroke estimate() { return {kVermillion, 1.5, Dash::Solid}; }
inline Stroke map_wall() { return {kBlue, 2.5, Dash::Solid}; }
inline Stroke survey_wall() { return {kBlack, 1, Dash::Dashed}; }
inline Stroke removed_wall() { return {kVermillion, 2, Dash::Dotted}; }  // judged not there
inline Stroke region() { return {kPurple, 2, Dash::Dotted}; }
inline Mark wall_end() { return {kOrange, 0.25, 3, false}; }
inline Mark landmark() { return {kGreen, 0.3, 4, false}; }
inline Colour laser_point() { return kSky; }
}  // namespace style

class Figure {
 public:
  // `title` says what the picture is; `subtitle` which run (the input, the
  // pipeline, the seed) or what the numbers are.
  explicit Figure(std::string title, std::string subtitle = "");

  // Preferred scale. The figure keeps its drawing at least kMinDrawingPx
  // wide (a small site is enlarged) and at most kMaxSidePx a side (a
  // diverged estimate is shrunk).
  static constexpr double kMinDrawingPx = 640, kMaxSidePx = 6000;
  void set_scale(double px_per_m) { px_per_m_ = px_per_m; }
  // What the drawing covers: everything drawn plus `pad_m` all round, unless
  // set explicitly.
  void set_extent(double xmin, double ymin, double xmax, double ymax);
  void set_padding(double pad_m) { pad_m_ = pad_m; }

  // Geometry in metres. A non-empty `legend` adds an entry (once per label).
  void polyline(std::vector<Eigen::Vector2d> pts, Stroke stroke, const std::string& legend = "", bool closed = false);
  void segments(std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segs, Stroke stroke,
                const std::string& legend = "");
  void marks(std::vector<Eigen::Vector2d> centres, Mark mark, const std::string& legend = "");
  void points(std::vector<Eigen::Vector2d> pts, Colour colour, const std::string& legend = "");
  void polygon(std::vector<Eigen::Vector2d> outline, Colour fill, std::optional<Stroke> edge = std::nullopt,
               const std::string& legend = "");
  // 2-sigma ellipse: semi-axes (m) and the major axis' angle (rad).
  void ellipse(const Eigen::Vector2d& centre, double a, double b, double angle, Stroke stroke,
               const std::string& legend = "");
  void label(const Eigen::Vector2d& at, std::string text, Colour colour = style::kBlack);
  // An image (BGR, 8 bit) covering [xmin, xmax] x [ymin, ymax]: a shaded
  // terrain, a height map. Drawn where it is in the layer order.
  void raster(cv::Mat bgr, double xmin, double ymin, double xmax, double ymax);
  // A colour bar in the bottom band: `colour_of(t)` for t in [0, 1] maps
  // [lo, hi] in `unit`.
  void colour_bar(double lo, double hi, std::string unit, std::function<Colour(double)> colour_of);

  // False when the file cannot be written.
  bool write_png(const std::string& file) const;
  bool write_svg(const std::string& file) const;
  std::string svg() const;
  // The PNG's pixels (BGR), for tests and for panels of a sheet.
  cv::Mat render() const;

  // Laid out: pixel size and the map from metres to pixels. Public for the
  // two writers and the tests.
  struct Layout;
  Layout layout() const;

  struct Item;
  struct LegendEntry;
  struct ColourBar {
    double lo = 0, hi = 1;
    std::string unit;
    std::function<Colour(double)> colour_of;
  };
  const std::vector<Item>& items() const { return items_; }
  const std::vector<LegendEntry>& legend() const { return legend_; }
  const std::string& title() const { return title_; }
  const std::string& subtitle() const { return subtitle_; }
  const std::optional<ColourBar>& bar() const { return bar_; }

 private:
  void grow(const Eigen::Vector2d& p);
  void add(Item item, const std::string& legend);

  std::string title_, subtitle_;
  double px_per_m_ = 4, pad_m_ = 3;
  std::optional<std::array<double, 4>> extent_;
  std::array<double, 4> drawn_{1e300, 1e300, -1e300, -1e300};
  std::vector<Item> items_;
  std::vector<LegendEntry> legend_;
  std::optional<ColourBar> bar_;
};

// The items and the layout, for the writers.
struct Figure::Item {
  enum Kind { Polyline, Segments, Marks, Points, Polygon, Ellipse, Label, Raster } kind = Polyline;
  Item() = default;
  explicit Item(Kind k) : kind(k) {}
  std::vector<Eigen::Vector2d> pts;  // polyline, marks, points, polygon; segments as pairs a0 b0 a1 b1 ...
  Stroke stroke;
  Mark mark;
  Colour fill;
  bool has_edge = false, closed = false;
  double a = 0, b = 0, angle = 0;  // ellipse
  std::string text;                // label
  std::string layer;               // its legend label, if any (the SVG's group class)
  cv::Mat image;                   // raster
  std::array<double, 4> box{};     // raster extent
};

struct Figure::LegendEntry {
  std::string label;
  Item sample;  // drawn small: a line, a mark, dots or a patch
  cv::Point at; // top-left of the entry in the picture (set by the layout)
};

struct Figure::Layout {
  int width = 0, height = 0;
  int title_h = 0, legend_y = 0, legend_h = 0, drawing_y = 0, drawing_h = 0, bottom_y = 0;
  double xmin = 0, ymax = 0, scale = 1;  // metres -> pixels of the drawing
  int drawing_x = 0, drawing_w = 0;
  std::vector<cv::Point> legend_at;  // per legend entry, top-left
  cv::Point2d px(const Eigen::Vector2d& p) const;
  // A round length (1, 2, 5 x 10^k m) about 120 px long.
  double scale_bar_m() const;
};

// Text metrics shared by both writers (OpenCV's Hershey font; the SVG's
// sans-serif is about as wide).
constexpr double kTitleFont = 0.65, kTextFont = 0.45;
int text_width(const std::string& s, double font);

}  // namespace wallslam::canvas
