#include "cekf_backend.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using MatrixXe = LongMatrix;

namespace {

// P_BB0 - P_BA0 Psi P_A0B' (B' a subset of B's columns, `right`): Psi P_A0B'
// in long double, where Psi cancels most of its digits, and the large
// product in double, where Eigen's blocked kernels make it cheap. Within
// 1e-9 of the EKF as summing it all in long double was (CekfEquivalence).
MatrixXd folded_covariance(const MatrixXd& p_bb0, const MatrixXd& p_a0b, const MatrixXd& right, const MatrixXe& psi) {
  const MatrixXd psi_right = (psi * right.cast<long double>()).cast<double>();
  MatrixXd p = p_bb0;
  p.noalias() -= p_a0b.transpose() * psi_right;
  return p;
}

}  // namespace

void CekfBackend::reset(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) {
  levels_.clear();
  top_.clear();
  merge_.reset();
  Level vm;
  vm.x = pose;
  vm.p = cov;
  vm.tracks = false;
  levels_.push_back(std::move(vm));
  steps_ = 0;
}

void CekfBackend::predict(const Eigen::Vector3d& delta, const Eigen::Matrix3d& delta_cov) {
  Level& a = visible();
  const filters::PoseStep s = filters::compose_pose(a.x.head<3>(), delta, delta_cov);
  a.x.head<3>() = s.pose;
  const Index n = a.size();
  const MatrixXd cross = s.j_pose * a.p.topRightCorner(3, n - 3);
  a.p.topRightCorner(3, n - 3) = cross;
  a.p.bottomLeftCorner(n - 3, 3) = cross.transpose();
  a.p.topLeftCorner<3, 3>() = s.j_pose * a.p.topLeftCorner<3, 3>() * s.j_pose.transpose() + s.noise;
  // Phi = J Phi, J being the identity on the points.
  if (a.tracks) a.phi.topRows(3) = (s.j_pose * a.phi.topRows(3)).eval();
  ++steps_;
  if (merge_) advance_merge(options_.merge_work_per_step);
}

filters::Vec2 CekfBackend::point(int id) const {
  const Level& l = levels_.at(top_.at(id));
  return l.x.segment<2>(l.at.at(id));
}

Eigen::Matrix2d CekfBackend::point_cov(int id) const {
  const Level& l = levels_.at(top_.at(id));
  const Index i = l.at.at(id);
  return l.p.block<2, 2>(i, i);
}

bool CekfBackend::is_current(int id) const {
  auto it = top_.find(id);
  return it != top_.end() && it->second + 1 == levels_.size();
}

std::vector<int> CekfBackend::point_ids() const {
  std::vector<int> ids;
  for (const auto& [id, level] : top_) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::size_t CekfBackend::state_size() const { return 3 + 2 * top_.size(); }

std::vector<Index> CekfBackend::state_indices(const Level& level, const std::vector<int>& ids) const {
  std::vector<Index> idx = {0, 1, 2};
  for (int id : ids) {
    const Index i = level.at.at(id);
    idx.push_back(i);
    idx.push_back(i + 1);
  }
  return idx;
}

void CekfBackend::maybe_freeze() {
  if (visible_points() >= options_.visible_map_max_points) start_new_visible_map();
}

void CekfBackend::start_new_visible_map() {
  const Level& old = visible();
  Level vm;
  vm.x = old.x.head<3>();
  vm.p = old.p.topLeftCorner<3, 3>();
  vm.phi = MatrixXd::Identity(3, 3);
  vm.info.set_zero(3);
  levels_.push_back(std::move(vm));
  ++visible_maps_;
  max_depth_seen_ = std::max(max_depth_seen_, chain_depth());
  if (chain_depth() > options_.max_chain_depth && !merge_) begin_merge();
}

MatrixXd CekfBackend::initial_rows(const Level& father, int id, const Level& level) const {
  const Index fi = father.at.at(id);
  MatrixXd rows = MatrixXd::Zero(2, level.size());
  rows.leftCols<3>() = father.p.block(fi, 0, 2, 3);
  for (std::size_t k = 0; k < level.members.size(); ++k) {
    const int m = level.members[k];
    if (!level.from_father.count(m)) continue;  // new in this level: no correlation at its start
    rows.block<2, 2>(0, 3 + 2 * static_cast<Index>(k)) = father.p.block<2, 2>(fi, father.at.at(m));
  }
  return rows;
}

void CekfBackend::append(Level& level, const std::vector<int>& ids, const VectorXd& x, const MatrixXd& p_cols,
                         const MatrixXd& p_block, const MatrixXd& phi_rows, bool from_father) {
  const Index n = level.size(), k = x.size();
  level.x.conservativeResize(n + k);
  level.x.tail(k) = x;
  level.p.conservativeResize(n + k, n + k);
  level.p.topRightCorner(n, k) = p_cols;
  level.p.bottomLeftCorner(k, n) = p_cols.transpose();
  level.p.bottomRightCorner(k, k) = p_block;
  if (level.tracks) {
    level.phi.conservativeResize(n + k, n + k);
    level.phi.topRightCorner(n, k).setZero();
    level.phi.bottomRows(k) = phi_rows;
    level.info.grow(n + k);
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    level.members.push_back(ids[i]);
    level.at[ids[i]] = n + 2 * static_cast<Index>(i);
    if (from_father) level.from_father.insert(ids[i]);
  }
}

void CekfBackend::bring_into(std::size_t k, int id) {
  const Level& father = levels_[k - 1];
  Level& level = levels_[k];
  const MatrixXd r0 = initial_rows(father, id, level);  // P_{i,A0}
  const MatrixXe r0e = r0.cast<long double>();
  const Index fi = father.at.at(id);
  const filters::Vec2 x = father.x.segment<2>(fi) + (r0e * level.info.theta()).cast<double>();
  const MatrixXd p_col = level.phi * r0.transpose();
  const MatrixXe r0_psi = r0e * level.info.psi();
  const Eigen::Matrix2d p_ii =
      (father.p.block<2, 2>(fi, fi).cast<long double>() - r0_psi * r0e.transpose()).cast<double>();
  MatrixXd phi_row(2, level.size() + 2);
  phi_row << -r0_psi.cast<double>(), MatrixXd::Identity(2, 2);
  append(level, {id}, x, p_col, p_ii, phi_row, true);
}

void CekfBackend::move_up(int id) {
  // One level at a time, each son applying its own matrices.
  const std::size_t top = top_.at(id), last = levels_.size() - 1;
  for (std::size_t k = top + 1; k <= last; ++k) bring_into(k, id);
  top_[id] = last;
  ++moved_up_;
}

void CekfBackend::activate(const std::vector<int>& ids) {
  bool all_current = true;
  for (int id : ids) {
    if (!has_point(id)) throw std::logic_error("cekf: no point " + std::to_string(id));
    all_current = all_current && is_current(id);
  }
  if (all_current) return;
  maybe_freeze();
  for (int id : ids)
    if (!is_current(id)) move_up(id);
}

MatrixXd CekfBackend::innovation_cov(const std::vector<int>& ids, const MatrixXd& h, const MatrixXd& r) const {
  bool all_current = true;
  for (int id : ids) all_current = all_current && is_current(id);
  const Level& a = visible();
  if (all_current) {
    const auto idx = state_indices(a, ids);
    return h * a.p(idx, idx) * h.transpose() + r;
  }
  // Points down the chain: their own (older) covariance, without the cross
  // terms with the pose, which only the move-up would give. Good enough to
  // gate with.
  MatrixXd s = h.leftCols<3>() * a.p.topLeftCorner<3, 3>() * h.leftCols<3>().transpose() + r;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto hk = h.middleCols<2>(3 + 2 * static_cast<Index>(k));
    s += hk * point_cov(ids[k]) * hk.transpose();
  }
  return s;
}

bool CekfBackend::update(const std::vector<int>& ids, const VectorXd& innovation, const MatrixXd& h, const MatrixXd& r) {
  ++steps_;
  Level& a = visible();
  for (int id : ids)
    if (!is_current(id)) throw std::logic_error("cekf: update on a point not in the visible map");
  const auto idx = state_indices(a, ids);
  const MatrixXd pht = a.p(Eigen::all, idx) * h.transpose();  // n x m
  const MatrixXd s = h * pht(idx, Eigen::all) + r;
  const Eigen::LLT<MatrixXd> llt(s);
  if (llt.info() != Eigen::Success) {
    report("step " + std::to_string(steps_) + ": innovation covariance not positive definite; update skipped");
    return false;
  }
  const MatrixXd w = llt.solve(pht.transpose()).transpose();  // n x m
  if (a.tracks) {
    // Psi and theta with Phi as it was before this update.
    const MatrixXd h_phi = h * a.phi(idx, Eigen::all);  // m x n
    const MatrixXd s_inv_h_phi = llt.solve(h_phi);      // m x n
    a.info.add(h_phi, s_inv_h_phi, innovation);
    a.phi.noalias() -= w * h_phi;
  }
  a.x.noalias() += w * innovation;
  a.x(2) = geometry::wrap_angle(a.x(2));
  a.p.noalias() -= w * pht.transpose();
  filters::symmetrize(a.p);
  if (const auto bad = filters::negative_variance(a.p, idx))
    report("step " + std::to_string(steps_) + ": covariance lost positive definiteness (visible state " + std::to_string(*bad) + ")");
  return true;
}

std::vector<int> CekfBackend::add_points(const std::vector<filters::Vec2>& means, const MatrixXd& g_pose, const MatrixXd& c,
                                         filters::InitMethod method, double large_variance) {
  maybe_freeze();
  Level& a = visible();
  const Index n = a.size(), k = static_cast<Index>(2 * means.size());
  MatrixXd cross = MatrixXd::Zero(k, n);   // new points against A
  MatrixXd block(k, k);
  MatrixXd phi_rows = MatrixXd::Zero(k, n);
  switch (method) {
    case filters::InitMethod::Full:
      cross = g_pose * a.p.topRows(3);
      if (a.tracks) phi_rows = g_pose * a.phi.topRows(3);  // so that P_new,B = G P_pose,B
      block = g_pose * a.p.topLeftCorner<3, 3>() * g_pose.transpose() + c;
      break;
    case filters::InitMethod::Paper:
      cross.leftCols<3>() = g_pose * a.p.topLeftCorner<3, 3>();
      block = g_pose * a.p.topLeftCorner<3, 3>() * g_pose.transpose() + c;
      break;
    case filters::InitMethod::LargeVariance:
      block = large_variance * MatrixXd::Identity(k, k);
      break;
  }
  // The new points as a block: against A (cross), among themselves (block),
  // and their rows of Phi (new points are the identity on themselves).
  std::vector<int> ids;
  VectorXd x(k);
  for (Index i = 0; i < k / 2; ++i) {
    ids.push_back(next_id_++);
    x.segment<2>(2 * i) = means[static_cast<std::size_t>(i)];
    top_[ids.back()] = levels_.size() - 1;
  }
  MatrixXd phi_new(k, n + k);
  phi_new << phi_rows, MatrixXd::Identity(k, k);
  append(a, ids, x, cross.transpose(), block, phi_new, false);
  return ids;
}

void CekfBackend::extend_point(int id, int anchor, double s) {
  if (!is_current(id) || !is_current(anchor)) throw std::logic_error("cekf: extending a point not in the visible map");
  // A linear map of the visible states: x_A <- F x_A, P_AA <- F P_AA F^T
  // and, as P_AB = Phi P_AB0, Phi <- F Phi (as in the prediction).
  Level& l = visible();
  const Index i = l.at.at(id), a = l.at.at(anchor);
  l.x.segment<2>(i) = l.x.segment<2>(a) + s * (l.x.segment<2>(i) - l.x.segment<2>(a));
  const MatrixXd rows = (1 - s) * l.p.middleRows<2>(a) + s * l.p.middleRows<2>(i);
  l.p.middleRows<2>(i) = rows;
  const MatrixXd cols = (1 - s) * l.p.middleCols<2>(a) + s * l.p.middleCols<2>(i);
  l.p.middleCols<2>(i) = cols;
  filters::symmetrize(l.p);
  if (l.tracks) {
    const MatrixXd phi_rows = (1 - s) * l.phi.middleRows<2>(a) + s * l.phi.middleRows<2>(i);
    l.phi.middleRows<2>(i) = phi_rows;
  }
}

CekfBackend::FoldStart CekfBackend::fold_start(const Level& father, const Level& son) const {
  FoldStart s;
  for (int id : father.members)
    if (!son.at.count(id)) {
      s.b_ids.push_back(id);
      s.b_idx.push_back(father.at.at(id));
      s.b_idx.push_back(father.at.at(id) + 1);
    }
  const Index na = son.size(), nb = static_cast<Index>(s.b_idx.size());
  s.p_a0b = MatrixXd::Zero(na, nb);
  s.p_a0b.topRows(3) = father.p(std::vector<Index>{0, 1, 2}, s.b_idx);
  for (std::size_t m = 0; m < son.members.size(); ++m) {
    const int id = son.members[m];
    if (!son.from_father.count(id)) continue;
    const Index fi = father.at.at(id);
    s.p_a0b.middleRows<2>(3 + 2 * static_cast<Index>(m)) = father.p(std::vector<Index>{fi, fi + 1}, s.b_idx);
  }
  Level& f = s.folded;
  f.members = son.members;
  f.members.insert(f.members.end(), s.b_ids.begin(), s.b_ids.end());
  for (std::size_t m = 0; m < f.members.size(); ++m) f.at[f.members[m]] = 3 + 2 * static_cast<Index>(m);
  f.x.resize(na + nb);
  f.x << son.x, father.x(s.b_idx) + (s.p_a0b.cast<long double>().transpose() * son.info.theta()).cast<double>();
  f.tracks = false;
  return s;
}

CekfBackend::Level CekfBackend::collapse() const {
  Level f = levels_.front();
  for (std::size_t k = 1; k < levels_.size(); ++k) {
    const Level& l = levels_[k];
    FoldStart s = fold_start(f, l);
    const MatrixXd p_ab = l.phi * s.p_a0b;
    const MatrixXd p_bb = folded_covariance(f.p(s.b_idx, s.b_idx), s.p_a0b, s.p_a0b, l.info.psi());
    Level next = std::move(s.folded);
    next.p.resize(next.x.size(), next.x.size());
    next.p << l.p, p_ab, p_ab.transpose(), p_bb;
    filters::symmetrize(next.p);
    f = std::move(next);
  }
  return f;
}

void CekfBackend::begin_merge() {
  Merge m;
  m.son = levels_[1];
  m.start = fold_start(levels_[0], m.son);
  m.psi_e = m.son.info.psi();
  const Index n = m.start.folded.x.size();
  m.start.folded.p.resize(n, n);
  merge_ = std::move(m);
  ++merges_;
  advance_merge(options_.merge_work_per_step);
}

void CekfBackend::advance_merge(double work) {
  Merge& m = *merge_;
  FoldStart& f = m.start;
  const Index na = m.son.size(), nb = static_cast<Index>(f.b_idx.size()), left = nb - m.done;
  // A column of B costs its P_AB (na^2), Psi P_A0B (na^2) and P_BB (nb na).
  const double per_column = 2.0 * double(na) * double(na) + double(nb) * double(na);
  const Index w = work > 0 ? std::clamp(static_cast<Index>(work / per_column), Index(1), std::max(left, Index(1))) : left;
  if (w > 0 && left > 0) {
    const Index c0 = m.done;
    const std::vector<Index> cols(f.b_idx.begin() + c0, f.b_idx.begin() + c0 + w);
    const MatrixXd slice = f.p_a0b.middleCols(c0, w);
    f.folded.p.block(0, na + c0, na, w) = m.son.phi * slice;
    f.folded.p.block(na, na + c0, nb, w) = folded_covariance(levels_[0].p(f.b_idx, cols), f.p_a0b, slice, m.psi_e);
    m.done += w;
    ++merging_steps_;
  }
  if (m.done == nb) finish_merge();
}

void CekfBackend::finish_merge() {
  Merge m = std::move(*merge_);
  merge_.reset();
  Level& merged = m.start.folded;
  const Index na = m.son.size(), nb = static_cast<Index>(m.start.b_idx.size());
  // P_BB came column slice by column slice, each from the same formula:
  // symmetric to rounding, and not averaged here, which would touch all of
  // it in one step.
  merged.p.topLeftCorner(na, na) = m.son.p;
  merged.p.bottomLeftCorner(nb, na) = merged.p.topRightCorner(na, nb).transpose();
  levels_.erase(levels_.begin(), levels_.begin() + 2);
  levels_.insert(levels_.begin(), std::move(merged));
  for (auto& [id, level] : top_) level = level <= 1 ? 0 : level - 1;
  if (chain_depth() > options_.max_chain_depth) begin_merge();
}

void CekfBackend::global_update() {
  ++global_updates_;
  merge_.reset();  // the collapse does all of it
  if (levels_.size() == 1) return;
  Level full = collapse();
  full.tracks = false;
  full.phi.resize(0, 0);
  full.info.set_zero(0);
  full.from_father.clear();
  levels_.clear();
  levels_.push_back(std::move(full));
  for (auto& [id, level] : top_) level = 0;
  start_new_visible_map();
}

void CekfBackend::full_state(VectorXd& x, MatrixXd& p, std::vector<int>& ids) const {
  const Level f = collapse();
  x = f.x;
  p = f.p;
  ids = f.members;
}

}  // namespace wallslam::filters
