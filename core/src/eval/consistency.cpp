#include "wallslam/eval/consistency.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <Eigen/Cholesky>

#include "wallslam/error.hpp"
#include "wallslam/geometry/angles.hpp"
#include "wallslam/strings.hpp"

namespace wallslam::eval {

namespace {

// Quantile of the standard normal (Acklam's rational approximation).
double normal_quantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double lo = 0.02425, hi = 1 - lo;
  if (p < lo) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > hi) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

}  // namespace

double chi2_quantile(double p, double k) {
  const double z = normal_quantile(p);
  const double h = 2.0 / (9.0 * k);
  return k * std::pow(std::max(0.0, 1 - h + z * std::sqrt(h)), 3);
}

AneesBounds anees_bounds(std::size_t runs, std::size_t dof, double confidence) {
  const double k = double(runs * dof), tail = (1 - confidence) / 2;
  return {chi2_quantile(tail, k) / double(runs), chi2_quantile(1 - tail, k) / double(runs)};
}

AneesReport anees_report(const std::vector<std::vector<double>>& nees, std::size_t dof) {
  AneesReport r;
  r.runs = nees.size();
  if (nees.empty()) return r;
  r.steps = nees.front().size();
  double sum = 0;
  for (const auto& run : nees) {
    r.steps = std::min(r.steps, run.size());
    for (double x : run) sum += x;
    r.samples += run.size();
  }
  r.anees = r.samples ? sum / double(r.samples) : 0;
  r.step_bounds = anees_bounds(r.runs, dof);
  r.overall_bounds = anees_bounds(r.samples, dof);
  std::size_t inside = 0;
  for (std::size_t k = 0; k < r.steps; ++k) {
    double s = 0;
    for (const auto& run : nees) s += run[k];
    const double avg = s / double(r.runs);
    inside += avg >= r.step_bounds.lower && avg <= r.step_bounds.upper;
  }
  r.fraction_in_bounds = r.steps ? double(inside) / double(r.steps) : 0;
  return r;
}

std::vector<PoseWithCovariance> read_pose_covariances(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(core::SourceLocation(file.string()), "cannot read the pose covariance file");
  std::vector<PoseWithCovariance> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1 && line.rfind("t,", 0) == 0) continue;  // header
    if (line.empty()) continue;
    const auto f = core::split(line, ',');
    if (f.size() != 10)
      throw core::InputError(core::SourceLocation(file.string(), number),
                             "expected 10 fields (t,x,y,theta,cxx,cxy,cxt,cyy,cyt,ctt), found " + std::to_string(f.size()));
    double v[10];
    for (int i = 0; i < 10; ++i) {
      char* end = nullptr;
      v[i] = std::strtod(f[static_cast<std::size_t>(i)].c_str(), &end);
      if (end == f[static_cast<std::size_t>(i)].c_str() || *end != '\0' || !std::isfinite(v[i]))
        throw core::InputError(core::SourceLocation(file.string(), number),
                               "field " + std::to_string(i + 1) + " is not a number");
    }
    PoseWithCovariance p;
    p.t = v[0];
    p.pose = {v[1], v[2], v[3]};
    p.cov << v[4], v[5], v[6], v[5], v[7], v[8], v[6], v[8], v[9];
    out.push_back(p);
  }
  return out;
}

std::optional<PoseNees> nees_of(const Eigen::Vector3d& error, const Eigen::Matrix3d& cov) {
  const Eigen::LLT<Eigen::Matrix3d> llt(cov);
  if (llt.info() != Eigen::Success || cov.diagonal().minCoeff() < 1e-12) return std::nullopt;
  const Eigen::Vector2d position = error.head<2>();
  return PoseNees{error.dot(llt.solve(error)), position.dot(cov.topLeftCorner<2, 2>().llt().solve(position)),
                  error.z() * error.z() / cov(2, 2)};
}

std::vector<double> pose_nees(const std::vector<PoseWithCovariance>& est, const std::vector<core::io::StampedPose>& gt,
                              double max_dt) {
  std::vector<double> nees;
  std::size_t j = 0;
  for (const auto& e : est) {
    while (j + 1 < gt.size() && std::abs(gt[j + 1].t - e.t) <= std::abs(gt[j].t - e.t)) ++j;
    if (gt.empty() || std::abs(gt[j].t - e.t) > max_dt) continue;
    const Eigen::Vector3d err(e.pose.x() - gt[j].x, e.pose.y() - gt[j].y,
                              geometry::angle_diff(e.pose.z(), gt[j].yaw()));
    if (const auto n = nees_of(err, e.cov)) nees.push_back(n->pose);
  }
  return nees;
}

}  // namespace wallslam::eval
