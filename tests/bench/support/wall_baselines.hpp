#pragma once
// Two common line extractors to compare the range-weighted Hough with, both
// ending in the same segmentation and least-squares refit:
//  - OpenCV's Hough transform on a point set (cv::HoughLinesPointSet), lines
//    taken strongest first, their points removed in turn;
//  - split-and-merge over the scan order (Pavlidis & Horowitz), with the
//    usual collinear merge.

#include <vector>

#include "segments.hpp"

namespace wallslam::bench {

std::vector<features::WallSegment> opencv_hough_walls(const features::ScanPoints& scan, int max_lines,
                                                      const features::SegmentOptions& options);

std::vector<features::WallSegment> split_and_merge_walls(const features::ScanPoints& scan, double split_distance,
                                                         int min_points, const features::SegmentOptions& options);

}  // namespace wallslam::bench
