#include "cekf_backend.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>
#include <cmath>

#include "wallslam/geometry/angles.hpp"

namespace wallslam::filters {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using MatrixXe = LongMatrix;

namespace {

// out = P_BB0 - P_BA0 Psi P_A0B', `out` holding P_BB0 (B' a subset of B's
// columns, `right`): Psi P_A0B' in long double, where Psi cancels most of
// its digits, and the large product in double, where Eigen's blocked
// kernels make it cheap. Within 1e-9 of the EKF as summing it all in long
// double was (CekfEquivalence). In place: a merge's slices of a large map
// would otherwise allocate (and the kernel fault in) pages of their size,
// slice after slice.
void subtract_folded(Eigen::Ref<MatrixXd> out, const Eigen::Ref<const MatrixXd>& p_a0b,
                     const Eigen::Ref<const MatrixXd>& right, const MatrixXe& psi) {
  const MatrixXd psi_right = (psi * right.cast<long double>()).cast<double>();
  out.noalias() -= p_a0b.transpose() * psi_right;
}

// A merge's multiply-adds for one column of B: its P_AB (na r), Psi P_A0B
// (r^2) and P_BB from the diagonal down (the `left` columns from it on, r
// each).
double merge_column_work(double na, double r, double left) { return na * r + r * r + left * r; }

}  // namespace

void CekfBackend::reset(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) {
  worker_.join();
  merge_.reset();
  levels_.clear();
  top_.clear();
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
  if (merge_) advance_merge();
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
  const int limit = levels_.size() == 1 ? std::max(options_.visible_map_max_points, options_.plain_map_max_points)
                                        : options_.visible_map_max_points;
  if (visible_points() >= limit) start_new_visible_map();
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
  shorten_chain();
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

void CekfBackend::bring_into(std::size_t k, const std::vector<int>& ids) {
  const Level& father = levels_[k - 1];
  Level& level = levels_[k];
  // Only the level's initial states (the pose, the points it took from its
  // father) correlate with the points at the level's start; its matrices
  // are read on them alone.
  const std::vector<Index> init = state_indices(level, from_father_ids(level));
  const auto q = 2 * static_cast<Index>(ids.size());
  const Index n = level.size();
  MatrixXd r0(q, static_cast<Index>(init.size()));  // P_{i,A0}, two rows a point
  std::vector<Index> in_father;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    r0.middleRows<2>(2 * static_cast<Index>(i)) = initial_rows(father, ids[i], level)(Eigen::all, init);
    const Index fi = father.at.at(ids[i]);
    in_father.push_back(fi);
    in_father.push_back(fi + 1);
  }
  const MatrixXe r0e = r0.cast<long double>();
  const VectorXd x = father.x(in_father) + (r0e * level.info.theta()(init)).cast<double>();
  const MatrixXd p_cols = level.phi(Eigen::all, init) * r0.transpose();
  const MatrixXe r0_psi = r0e * level.info.psi_block(init);
  const MatrixXd p_block =
      (father.p(in_father, in_father).cast<long double>() - r0_psi * r0e.transpose()).cast<double>();
  MatrixXd phi_rows = MatrixXd::Zero(q, n + q);
  phi_rows(Eigen::all, init) = -r0_psi.cast<double>();
  phi_rows.rightCols(q).setIdentity();
  append(level, ids, x, p_cols, p_block, phi_rows, true);
}

void CekfBackend::move_up(const std::vector<int>& ids) {
  // One level at a time, each son applying its own matrices. A level takes
  // in all the points it lacks at once: it grows (its matrices copied) once,
  // not once a point.
  const std::size_t last = levels_.size() - 1;
  std::size_t lowest = last;
  for (int id : ids) lowest = std::min(lowest, top_.at(id));
  for (std::size_t k = lowest + 1; k <= last; ++k) {
    std::vector<int> lacking;
    for (int id : ids)
      if (top_.at(id) < k) lacking.push_back(id);
    bring_into(k, lacking);
  }
  for (int id : ids) top_[id] = last;
  moved_up_ += static_cast<int>(ids.size());
}

void CekfBackend::activate(const std::vector<int>& ids) {
  bool all_current = true;
  for (int id : ids) {
    if (!has_point(id)) throw std::logic_error("cekf: no point " + std::to_string(id));
    all_current = all_current && is_current(id);
  }
  if (all_current) return;
  maybe_freeze();
  std::vector<int> below;  // once each: corners share a point
  for (int id : ids)
    if (!is_current(id) && std::find(below.begin(), below.end(), id) == below.end()) below.push_back(id);
  move_up(below);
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
  filters::subtract_symmetric(a.p, w, pht);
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
  // The son's states at its start that the father holds (the pose, the
  // points moved up), and the same states in the father.
  const std::vector<int> moved = from_father_ids(son);
  s.a0_rows = state_indices(son, moved);
  s.a0_in_father = state_indices(father, moved);
  s.p_a0b = father.p(s.a0_in_father, s.b_idx);
  Level& f = s.folded;
  f.members = son.members;
  f.members.insert(f.members.end(), s.b_ids.begin(), s.b_ids.end());
  for (std::size_t m = 0; m < f.members.size(); ++m) f.at[f.members[m]] = 3 + 2 * static_cast<Index>(m);
  const LongVector theta_a0 = son.info.theta()(s.a0_rows);
  f.x.resize(son.size() + static_cast<Index>(s.b_idx.size()));
  f.x << son.x, father.x(s.b_idx) + (s.p_a0b.cast<long double>().transpose() * theta_a0).cast<double>();
  f.tracks = false;
  return s;
}

CekfBackend::Level CekfBackend::fold(const Level& father, const Level& son, FoldStart s) const {
  const MatrixXd p_ab = son.phi(Eigen::all, s.a0_rows) * s.p_a0b;
  MatrixXd p_bb = father.p(s.b_idx, s.b_idx);
  subtract_folded(p_bb, s.p_a0b, s.p_a0b, son.info.psi_block(s.a0_rows));
  Level f = std::move(s.folded);
  f.p.resize(f.x.size(), f.x.size());
  f.p << son.p, p_ab, p_ab.transpose(), p_bb;
  filters::symmetrize(f.p);
  return f;
}

CekfBackend::Level CekfBackend::collapse() const {
  Level f = levels_.front();
  for (std::size_t k = 1; k < levels_.size(); ++k) f = fold(f, levels_[k], fold_start(f, levels_[k]));
  return f;
}

CekfBackend::Level CekfBackend::compose(const Level& father, const Level& son) const {
  // The father's initial states (those its matrices act on), in the
  // father and in the composed map; the son's, in the father (sigma) and in
  // the son, and the father's other states (B), as the fold finds them.
  FoldStart start = fold_start(father, son);
  const std::vector<Index> sigma = start.a0_in_father, i_s = start.a0_rows, b_idx = start.b_idx;
  const std::vector<int> father_moved = from_father_ids(father);
  const std::vector<Index> i_f = state_indices(father, father_moved);
  Level c = fold(father, son, std::move(start));
  const std::vector<Index> i_c = state_indices(c, father_moved);
  const MatrixXd phi_sigma = father.phi(sigma, i_f);
  const MatrixXe phi_sigma_e = phi_sigma.cast<long double>();
  const MatrixXe psi_s_phi = son.info.psi_block(i_s) * phi_sigma_e;
  const Index n_c = c.size(), n_s = son.size();
  // Phi: the son's states through the son's Phi and the father's rows at
  // the son's start; the father's other states as the fold moved them
  // (P_jB - P_j,S0 Psi_s P_S0,B). Columns of states the map did not start
  // with act on nothing; they stay those of the identity.
  c.phi = MatrixXd::Identity(n_c, n_c);
  c.phi(Eigen::seqN(0, n_s), i_c) = son.phi(Eigen::all, i_s) * phi_sigma;
  c.phi(Eigen::seqN(n_s, n_c - n_s), i_c) =
      (father.phi(b_idx, i_f).cast<long double>() - father.p(b_idx, sigma).cast<long double>() * psi_s_phi)
          .cast<double>();
  LongMatrix psi = LongMatrix::Zero(n_c, n_c);
  psi(i_c, i_c) = father.info.psi_block(i_f) + phi_sigma_e.transpose() * psi_s_phi;
  LongVector theta = LongVector::Zero(n_c);
  theta(i_c) = father.info.theta()(i_f) + phi_sigma_e.transpose() * son.info.theta()(i_s);
  c.info.assign(psi, theta);
  c.tracks = true;
  c.from_father.insert(father_moved.begin(), father_moved.end());
  return c;
}

std::vector<int> CekfBackend::from_father_ids(const Level& level) const {
  std::vector<int> ids;
  for (int id : level.members)
    if (level.from_father.count(id)) ids.push_back(id);
  return ids;
}

std::size_t CekfBackend::union_points(std::size_t k) const {
  const Level& son = levels_[k + 1];
  return levels_[k].members.size() + son.members.size() - son.from_father.size();
}

double CekfBackend::composition_work(std::size_t k) const {
  const Level &father = levels_[k], &son = levels_[k + 1];
  const double r_f = 3.0 + 2.0 * static_cast<double>(father.from_father.size());
  const double r_s = 3.0 + 2.0 * static_cast<double>(son.from_father.size());
  const double b = static_cast<double>(father.size()) - r_s;
  // The fold's P_BB and P_AB, the father's other rows of Phi, and Psi.
  return b * b * r_s + double(son.size()) * r_s * b + b * r_s * r_f + r_f * r_f * r_s;
}

double CekfBackend::merge_work(std::size_t k) const {
  const Level& son = levels_[k];
  const double r = 3.0 + 2.0 * static_cast<double>(son.from_father.size());
  const double b = std::max(0.0, static_cast<double>(levels_[0].size()) - r);
  return b * merge_column_work(static_cast<double>(son.size()), r, b / 2);  // b/2 columns left on average
}

void CekfBackend::compose_at(std::size_t k) {
  levels_[k] = compose(levels_[k], levels_[k + 1]);
  levels_.erase(levels_.begin() + static_cast<std::ptrdiff_t>(k) + 1);
  for (auto& [id, level] : top_)
    if (level > k) --level;
  ++compositions_;
}

void CekfBackend::shorten_chain() {
  if (chain_depth() <= options_.max_chain_depth) return;
  const auto cap = static_cast<std::size_t>(options_.composed_map_max_points);
  const std::size_t last_frozen = levels_.size() - 2;
  // Small enough together, and cheap enough to compose in one step (a
  // map that took in many points of the oldest has large matrices to
  // compose: it goes into the oldest as it is); and, weighed, cheaper than
  // the merge it saves (see CekfOptions).
  const double work_max = options_.composition_work_max > 0 ? options_.composition_work_max : HUGE_VAL;
  const auto fits = [&](std::size_t k) {
    return cap > 0 && k + 1 <= last_frozen && union_points(k) <= cap && composition_work(k) <= work_max &&
           options_.composition_cost_weight * composition_work(k) <= merge_work(k + 1);
  };
  // The oldest local map is full: into the oldest map with it.
  if (!merge_ && !fits(1)) begin_merge();
  // Maps a merge under way holds are left alone.
  for (std::size_t k = merge_ ? 2 : 1; k + 1 <= last_frozen; ++k)
    if (fits(k)) {
      compose_at(k);
      return;
    }
}

void CekfBackend::begin_merge() {
  Merge m;
  m.son = levels_[1];
  m.start = fold_start(levels_[0], m.son);
  m.psi_e = m.son.info.psi_block(m.start.a0_rows);
  m.phi_a0 = m.son.phi(Eigen::all, m.start.a0_rows);
  const Index na = m.son.size(), nb = static_cast<Index>(m.start.b_idx.size()), n = na + nb;
  m.start.folded.p.resize(n, n);
  // The slices, of about `work` each.
  const double r = static_cast<double>(m.start.a0_rows.size()), work = options_.merge_work_per_step;
  for (Index done = 0; done < nb;) {
    const Index left = nb - done;
    const double per_column = merge_column_work(double(na), r, double(left));
    const Index w = work > 0 ? std::clamp(static_cast<Index>(work / per_column), Index(1), left) : left;
    m.offsets.push_back(done);
    m.widths.push_back(w);
    done += w;
  }
  if (m.widths.empty()) {
    m.offsets.push_back(0);
    m.widths.push_back(0);
  }
  merge_ = std::move(m);
  ++merges_;
  if (options_.merge_in_background && merge_->widths.size() > 1) {
    // The oldest map's covariance stays where it is (no map is written
    // below the merge while it runs); the slices write apart.
    Merge* job = &*merge_;
    const Eigen::Map<const MatrixXd> root(levels_[0].p.data(), levels_[0].p.rows(), levels_[0].p.cols());
    worker_.start([job, root] {
      while (take_slice(*job, root)) {
      }
    });
  }
  advance_merge();
}

bool CekfBackend::take_slice(Merge& m, const Eigen::Ref<const MatrixXd>& root_p) {
  const std::size_t i = m.taken.next();
  if (i >= m.widths.size()) return false;
  merge_slice(m, root_p, i);
  return true;
}

void CekfBackend::merge_slice(Merge& m, const Eigen::Ref<const MatrixXd>& root_p, std::size_t i) {
  FoldStart& f = m.start;
  const Index na = m.son.size(), nb = static_cast<Index>(f.b_idx.size()), c0 = m.offsets[i], w = m.widths[i],
              left = nb - c0;
  if (w <= 0 || left <= 0) return;
  const std::vector<Index> rows(f.b_idx.begin() + c0, f.b_idx.end()), cols(rows.begin(), rows.begin() + w);
  const MatrixXd slice = f.p_a0b.middleCols(c0, w);
  f.folded.p.block(0, na + c0, na, w).noalias() = m.phi_a0 * slice;
  // P_BB is symmetric: the slice's columns from the diagonal down, and
  // their mirror in the rows above.
  auto lower = f.folded.p.block(na + c0, na + c0, left, w);
  lower = root_p(rows, cols);
  subtract_folded(lower, f.p_a0b.rightCols(left), slice, m.psi_e);
  f.folded.p.block(na + c0, na + c0 + w, w, left - w) = lower.bottomRows(left - w).transpose();
}

void CekfBackend::advance_merge() {
  Merge& m = *merge_;
  ++m.steps;
  ++merging_steps_;
  // The pace of the slices on the scan path: by a merge's n-th step, n
  // slices begun. A worker ahead of it leaves this step nothing to do; one
  // behind gets help, a slice per step, so that no step waits for more than
  // the slice the worker is on.
  if (m.taken.value() < m.steps) take_slice(m, levels_[0].p);
  if (m.steps < m.widths.size()) return;
  worker_.finish();
  finish_merge();
}

void CekfBackend::finish_merge() {
  Merge m = std::move(*merge_);
  merge_.reset();
  Level& merged = m.start.folded;
  const Index na = m.son.size(), nb = static_cast<Index>(m.start.b_idx.size());
  // P_BB came column slice by column slice, symmetric by construction.
  merged.p.topLeftCorner(na, na) = m.son.p;
  merged.p.bottomLeftCorner(nb, na) = merged.p.topRightCorner(na, nb).transpose();
  levels_.erase(levels_.begin(), levels_.begin() + 2);
  levels_.insert(levels_.begin(), std::move(merged));
  for (auto& [id, level] : top_) level = level <= 1 ? 0 : level - 1;
  shorten_chain();
}

void CekfBackend::global_update() {
  ++global_updates_;
  worker_.join();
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
