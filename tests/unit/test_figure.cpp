// The one drawing style of every picture: a Figure laid out once and
// written as PNG and SVG the same way.
#include <gtest/gtest.h>

#include <regex>

#include "test_support.hpp"
#include "wallslam/canvas/figure.hpp"

using namespace wallslam;
using canvas::Figure;
namespace st = canvas::style;

namespace {

std::vector<Eigen::Vector2d> line_across(double y) { return {{0, y}, {50, y}}; }

bool near(const cv::Vec3b& p, canvas::Colour c) {
  return std::abs(p[0] - c.b) < 40 && std::abs(p[1] - c.g) < 40 && std::abs(p[2] - c.r) < 40;
}

// How many pixels along the row of y (m) have about this colour (lines are
// anti-aliased).
int pixels_of(const Figure& f, const cv::Mat& img, double y, canvas::Colour c) {
  const auto l = f.layout();
  const int row = static_cast<int>(std::lround(l.px({0, y}).y));
  int n = 0;
  for (int x = l.drawing_x; x < l.drawing_x + l.drawing_w; ++x) n += near(img.at<cv::Vec3b>(row, x), c);
  return n;
}

}  // namespace

TEST(Figure, TheLegendHasOneEntryPerLabelInDrawingOrder) {
  Figure f("Map", "a run");
  f.polyline(line_across(1), st::truth(), "true path");
  f.polyline(line_across(2), st::estimate(), "estimated path");
  f.segments({{{0, 3}, {5, 3}}}, st::map_wall(), "map walls");
  f.segments({{{0, 4}, {5, 4}}}, st::map_wall(), "map walls");
  f.polyline(line_across(5), st::estimate());  // no label: no entry
  ASSERT_EQ(f.legend().size(), 3u);
  EXPECT_EQ(f.legend()[0].label, "true path");
  EXPECT_EQ(f.legend()[1].label, "estimated path");
  EXPECT_EQ(f.legend()[2].label, "map walls");
}

TEST(Figure, TheTruthAddedFirstLiesUnderTheEstimate) {
  Figure f("Paths");
  const canvas::Stroke broad{st::kGrey, 9}, narrow{st::kVermillion, 3};
  f.polyline(line_across(10), broad, "true path");
  f.polyline(line_across(10), narrow, "estimated path");
  const cv::Mat img = f.render();
  // Along the shared line the estimate's colour shows, the truth's broader
  // line shows on either side of it.
  EXPECT_GT(pixels_of(f, img, 10, narrow.colour), 300);
  EXPECT_GT(pixels_of(f, img, 10 + 3 / f.layout().scale, broad.colour), 300);
}

TEST(Figure, DashedLinesLeaveGaps) {
  Figure solid("s"), dashed("d");
  solid.polyline(line_across(10), {st::kBlue, 3, canvas::Dash::Solid});
  dashed.polyline(line_across(10), {st::kBlue, 3, canvas::Dash::Dashed});
  const int s = pixels_of(solid, solid.render(), 10, st::kBlue);
  const int d = pixels_of(dashed, dashed.render(), 10, st::kBlue);
  EXPECT_GT(s, 200);
  EXPECT_GT(d, s / 4);
  EXPECT_LT(d, s * 3 / 4);
}

TEST(Figure, ASmallSiteIsEnlargedAndADivergedOneShrunk) {
  Figure small("small");
  small.set_scale(4);
  small.polyline({{0, 0}, {10, 5}}, st::estimate());
  EXPECT_GE(small.layout().drawing_w, Figure::kMinDrawingPx);
  Figure huge("huge");
  huge.polyline({{0, 0}, {1e6, 1e5}}, st::estimate());
  const auto l = huge.layout();
  EXPECT_LE(l.drawing_w, Figure::kMaxSidePx + 1);
  EXPECT_LE(l.drawing_h, Figure::kMaxSidePx + 1);
  Figure nothing("nothing");  // nothing drawn: still a picture, of 10 m
  EXPECT_GT(nothing.layout().width, 0);
}

TEST(Figure, PngAndSvgHaveTheSameLayoutAndContent) {
  test::TempDir dir("figure");
  Figure f("Wall map", "slam_sim.yaml, seed 3");
  f.points({{1, 1}, {2, 2}}, st::laser_point(), "laser points");
  f.polyline(line_across(10), st::truth(), "true path");
  f.segments({{{0, 3}, {5, 3}}}, st::map_wall(), "map walls");
  f.marks({{5, 3}}, st::wall_end(), "seen wall ends");
  f.colour_bar(0, 6, "m high", [](double t) { return canvas::Colour{0, 0, static_cast<unsigned char>(255 * t)}; });
  ASSERT_TRUE(f.write_png((dir / "f.png").string()));
  ASSERT_TRUE(f.write_svg((dir / "f.svg").string()));
  const cv::Mat png = f.render();
  const std::string svg = test::read_file(dir / "f.svg");
  EXPECT_NE(svg.find("width=\"" + std::to_string(png.cols) + "\" height=\"" + std::to_string(png.rows) + "\""),
            std::string::npos);
  for (const char* text : {"Wall map", "slam_sim.yaml, seed 3", "laser points", "true path", "map walls",
                           "seen wall ends", "m high"})
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  EXPECT_TRUE(std::regex_search(svg, std::regex(">[0-9.]+ m</text>"))) << "a scale bar";
  EXPECT_NE(svg.find("class=\"map-walls\""), std::string::npos);
  // Layers in the order they were added.
  EXPECT_LT(svg.find("class=\"laser-points\""), svg.find("class=\"true-path\""));
  EXPECT_LT(svg.find("class=\"true-path\""), svg.find("class=\"map-walls\""));
}
