#pragma once
// Small SVG charts for the report: a line over time and a histogram, with
// axes, ticks and labels; the figures' palette (canvas::style).

#include <string>
#include <vector>

namespace wallslam::app {

std::string line_chart_svg(const std::vector<double>& x, const std::vector<double>& y, const std::string& title,
                           const std::string& x_label, const std::string& y_label);
// Values in bins of a round width; non-finite values are left out.
std::string histogram_svg(const std::vector<double>& values, const std::string& title, const std::string& x_label);

}  // namespace wallslam::app
