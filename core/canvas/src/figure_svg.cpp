// A Figure as SVG text: the same layout as the PNG, so that both agree;
// rasters embedded as PNG data, so that the file stands alone.
#include <opencv2/imgcodecs.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "wallslam/canvas/figure.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::canvas {

namespace {

// At most this many laser points go into an SVG (every n-th beyond it):
// a browser slows down long before a PNG does.
constexpr std::size_t kMaxSvgPoints = 60000;

std::string rgb(Colour c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string escaped(const std::string& s) { return core::xml_escaped(s); }

std::string stroke_attrs(const Stroke& s) {
  std::string a = "fill=\"none\" stroke=\"" + rgb(s.colour) + "\" stroke-width=\"" + num(s.width_px) +
                  "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  if (s.dash == Dash::Dashed) a += " stroke-dasharray=\"" + num(7 + 2 * s.width_px) + "," + num(4 + 2 * s.width_px) + "\"";
  if (s.dash == Dash::Dotted) a += " stroke-dasharray=\"1," + num(3 + 2 * s.width_px) + "\"";
  return a;
}

class SvgPainter {
 public:
  SvgPainter(std::ostream& out, const Figure::Layout& l) : out_(out), l_(l) {}

  std::string xy(const Eigen::Vector2d& p) const {
    const cv::Point2d q = l_.px(p);
    return num(q.x) + "," + num(q.y);
  }

  // Each layer a group whose class is its legend label ("map walls" ->
  // "map-walls"), so that a reader or a style sheet can pick it out.
  void item(const Figure::Item& it) {
    if (it.layer.empty()) return shape(it);
    std::string cls;
    for (char c : it.layer) cls += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
    out_ << "<g class=\"" << cls << "\">\n";
    shape(it);
    out_ << "</g>\n";
  }

  void shape(const Figure::Item& it) {
    using K = Figure::Item;
    switch (it.kind) {
      case K::Polyline:
        out_ << "<" << (it.closed ? "polygon" : "polyline") << " " << stroke_attrs(it.stroke) << " points=\"";
        for (const auto& p : it.pts) out_ << xy(p) << " ";
        out_ << "\"/>\n";
        break;
      case K::Segments:
        out_ << "<path " << stroke_attrs(it.stroke) << " d=\"";
        for (std::size_t i = 0; i + 1 < it.pts.size(); i += 2) out_ << "M" << xy(it.pts[i]) << "L" << xy(it.pts[i + 1]);
        out_ << "\"/>\n";
        break;
      case K::Marks:
        out_ << "<g>";
        for (const auto& c : it.pts) mark(l_.px(c), it.mark);
        out_ << "</g>\n";
        break;
      case K::Points: {
        const std::size_t every = (it.pts.size() + kMaxSvgPoints - 1) / kMaxSvgPoints;
        out_ << "<path fill=\"" << rgb(it.fill) << "\" d=\"";
        for (std::size_t i = 0; i < it.pts.size(); i += every) out_ << "M" << xy(it.pts[i]) << "h2v2h-2z";
        out_ << "\"/>\n";
        break;
      }
      case K::Polygon:
        out_ << "<polygon fill=\"" << rgb(it.fill) << "\"";
        if (it.has_edge) out_ << " stroke=\"" << rgb(it.stroke.colour) << "\" stroke-width=\"" << num(it.stroke.width_px) << "\"";
        out_ << " points=\"";
        for (const auto& p : it.pts) out_ << xy(p) << " ";
        out_ << "\"/>\n";
        break;
      case K::Ellipse: {
        const cv::Point2d c = l_.px(it.pts.front());
        out_ << "<ellipse cx=\"" << num(c.x) << "\" cy=\"" << num(c.y) << "\" rx=\"" << num(it.a * l_.scale)
             << "\" ry=\"" << num(it.b * l_.scale) << "\" transform=\"rotate(" << num(-it.angle * 180 / M_PI) << " "
             << num(c.x) << " " << num(c.y) << ")\" " << stroke_attrs(it.stroke) << "/>\n";
        break;
      }
      case K::Label: {
        const cv::Point2d c = l_.px(it.pts.front());
        text(it.text, c.x, c.y, 12, it.fill);
        break;
      }
      case K::Raster: {
        std::vector<uchar> png;
        cv::imencode(".png", it.image, png);
        const cv::Point2d a = l_.px({it.box[0], it.box[3]}), b = l_.px({it.box[2], it.box[1]});
        out_ << "<image x=\"" << num(a.x) << "\" y=\"" << num(a.y) << "\" width=\"" << num(b.x - a.x) << "\" height=\""
             << num(b.y - a.y) << "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" href=\"data:image/png;base64,"
             << core::base64(std::string_view(reinterpret_cast<const char*>(png.data()), png.size())) << "\"/>\n";
        break;
      }
    }
  }

  void mark(cv::Point2d c, const Mark& m) {
    const double r = std::max(m.min_px, m.radius_m * l_.scale);
    out_ << "<circle cx=\"" << num(c.x) << "\" cy=\"" << num(c.y) << "\" r=\"" << num(r) << "\" "
         << (m.ring ? "fill=\"none\" stroke=\"" + rgb(m.colour) + "\" stroke-width=\"2\"" : "fill=\"" + rgb(m.colour) + "\"")
         << "/>";
  }

  void text(const std::string& s, double x, double y, int size, Colour c = style::kBlack, bool bold = false) {
    out_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-family=\"sans-serif\" font-size=\"" << size
         << "\" fill=\"" << rgb(c) << "\"" << (bold ? " font-weight=\"bold\"" : "") << ">" << escaped(s) << "</text>\n";
  }

 private:
  std::ostream& out_;
  const Figure::Layout& l_;
};

void legend_sample(std::ostream& out, SvgPainter& p, const Figure::Item& s, cv::Point at) {
  using K = Figure::Item;
  const double mx = at.x + 14, my = at.y + 10;
  switch (s.kind) {
    case K::Marks: p.mark({mx, my}, {s.mark.colour, 0, std::min(6.0, std::max(3.0, s.mark.min_px)), s.mark.ring}); break;
    case K::Points:
      out << "<path fill=\"" << rgb(s.fill) << "\" d=\"M" << mx - 6 << "," << my - 2 << "h2v2h-2zM" << mx << "," << my
          << "h2v2h-2zM" << mx + 6 << "," << my + 2 << "h2v2h-2z\"/>";
      break;
    case K::Polygon:
      out << "<rect x=\"" << at.x + 2 << "\" y=\"" << at.y + 4 << "\" width=\"24\" height=\"12\" fill=\"" << rgb(s.fill) << "\""
          << (s.has_edge ? " stroke=\"" + rgb(s.stroke.colour) + "\"" : "") << "/>";
      break;
    case K::Ellipse:
      out << "<ellipse cx=\"" << mx << "\" cy=\"" << my << "\" rx=\"12\" ry=\"5\" " << stroke_attrs(s.stroke) << "/>";
      break;
    default:
      out << "<line x1=\"" << at.x << "\" y1=\"" << my << "\" x2=\"" << at.x + 28 << "\" y2=\"" << my << "\" "
          << stroke_attrs(s.stroke) << "/>";
      break;
  }
  out << "\n";
}

}  // namespace

bool Figure::write_svg(const std::string& file) const {
  std::ofstream f(file, std::ios::binary);
  f << svg();
  f.close();
  return !f.fail();
}

std::string Figure::svg() const {
  const Layout l = layout();
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << l.width << "\" height=\"" << l.height
      << "\" viewBox=\"0 0 " << l.width << " " << l.height << "\">\n";
  out << "<title>" << escaped(title_) << "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  SvgPainter p(out, l);
  p.text(title_, 12, 22, 17, style::kBlack, true);
  if (!subtitle_.empty()) p.text(subtitle_, 12, 42, 12, {80, 80, 80});
  out << "<g id=\"legend\">\n";
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    legend_sample(out, p, legend_[i].sample, l.legend_at[i]);
    p.text(legend_[i].label, l.legend_at[i].x + 34, l.legend_at[i].y + 14, 12);
  }
  out << "</g>\n<defs><clipPath id=\"drawing\"><rect x=\"" << l.drawing_x << "\" y=\"" << l.drawing_y << "\" width=\""
      << l.drawing_w << "\" height=\"" << l.drawing_h << "\"/></clipPath></defs>\n<g id=\"drawing\" clip-path=\"url(#drawing)\">\n";
  for (const auto& it : items_) p.item(it);
  out << "</g>\n<rect x=\"" << l.drawing_x - 0.5 << "\" y=\"" << l.drawing_y - 0.5 << "\" width=\"" << l.drawing_w + 1
      << "\" height=\"" << l.drawing_h + 1 << "\" fill=\"none\" stroke=\"#bebebe\"/>\n";
  const double len = l.scale_bar_m();
  const double x0 = l.drawing_x, y0 = l.bottom_y + 16, x1 = x0 + len * l.scale;
  char label[32];
  std::snprintf(label, sizeof label, "%g m", len);
  out << "<g id=\"scale\"><path fill=\"none\" stroke=\"black\" stroke-width=\"3\" d=\"M" << num(x0) << "," << y0 << "H"
      << num(x1) << "\"/><path stroke=\"black\" stroke-width=\"2\" d=\"M" << num(x0) << "," << y0 - 5 << "v10M" << num(x1)
      << "," << y0 - 5 << "v10\"/>\n";
  p.text(label, x1 + 8, y0 + 5, 12);
  out << "</g>\n";
  if (bar_) {
    char lo[32], hi[32];
    std::snprintf(lo, sizeof lo, "%.1f", bar_->lo);
    std::snprintf(hi, sizeof hi, "%.1f %s", bar_->hi, bar_->unit.c_str());
    const int w = 160, bx1 = l.width - 12 - text_width(hi, kTextFont) - 6, bx0 = bx1 - w, y = l.bottom_y + 10;
    out << "<defs><linearGradient id=\"bar\">";
    for (int i = 0; i <= 10; ++i) out << "<stop offset=\"" << i * 10 << "%\" stop-color=\"" << rgb(bar_->colour_of(i / 10.0)) << "\"/>";
    out << "</linearGradient></defs>\n<rect x=\"" << bx0 << "\" y=\"" << y << "\" width=\"" << w
        << "\" height=\"12\" fill=\"url(#bar)\" stroke=\"black\"/>\n";
    p.text(lo, bx0 - text_width(lo, kTextFont) - 6, y + 11, 12);
    p.text(hi, bx1 + 6, y + 11, 12);
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace wallslam::canvas
