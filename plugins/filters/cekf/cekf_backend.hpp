#pragma once
// The compressed EKF (Guivant & Nebot 2001) with the map as a chain of local
// maps (paper §II, ALGORITHMS §1).
//
// The visible map A (the pose and the points seen lately) is updated as an
// EKF of its own; the effect on everything else (B) accumulates in Phi, Psi
// and theta, of A's size. When A grows past a limit it is frozen into a local
// map and a new visible map begins with only the pose; each map keeps the
// matrices of its own active period, which relate it to its father. A point
// from down the chain is brought up one level at a time (single-feature
// move-up, paper eq. 1-3): at each level
//     x_i  = x_i0 + P_iA0 theta,   P_Ai = Phi P_A0i,   P_ii = P_ii0 - P_iA0 Psi P_A0i,
//     Phi' = [Phi 0; -P_iA0 Psi I],  Psi' = [Psi 0; 0 0],  theta' = [theta; 0],
// as if the point had been in A since the level began. A global update
// collapses the chain, level by level, into the full state:
//     X_B = X_B0 + P_BA0 theta,  P_AB = Phi P_A0B,  P_BB = P_BB0 - P_BA0 Psi P_A0B.
// Per update the cost is that of A, whatever the size of the map. A chain
// grown too deep has adjacent local maps composed into one, and its oldest
// two maps folded into one by that same step, spread over the predictions
// that follow and shared with a thread of its own, so no step stops for it.

#include <algorithm>
#include <optional>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>

#include "information_sum.hpp"
#include "merge_worker.hpp"
#include "filter_backend.hpp"

namespace wallslam::filters {

struct CekfOptions {
  int visible_map_max_points = 80;  // freeze the visible map beyond this many points
  // While the visible map is the whole map (nothing frozen yet), it is a
  // plain EKF and is frozen only beyond this many points, if more than the
  // above. Compression pays only once the map outside the visible map is
  // large: each update of a compressed visible map also updates Phi and
  // Psi (Psi in long double), about three times the work of the
  // covariance alone, and every point seen again is moved up. 0: the
  // paper's filter, compressed from the first visible map on.
  int plain_map_max_points = 0;
  int max_chain_depth = 12;         // local maps below the visible map before the oldest two are merged
  // Multiply-adds of that merge done per prediction, so that no step pays
  // for all of it (0: the whole merge in the step that needs it).
  double merge_work_per_step = 3e7;
  // The merge's slices done by a thread of their own instead, the result
  // taken at the step the last slice would have been done in (the same
  // answer at the same step either way).
  bool merge_in_background = true;
  // Two adjacent local maps above the oldest are composed into one (it
  // relates to their father as both did in turn) while their union holds
  // at most this many points, so that the oldest map takes in many at a
  // time (0: never; each local map is merged into it on its own).
  int composed_map_max_points = 600;
  // ... and while composing them costs at most this many multiply-adds,
  // done in one step (0: no bound).
  double composition_work_max = 3e7;
  // ... and while this many times its multiply-adds are at most those of
  // the merge into the oldest map it saves (0: whenever it fits). A
  // composition's products are in long double, a merge's mostly in double,
  // about 4 times faster. While the oldest map is small, its merges cost
  // less than compositions (mock town drive, SLAM stage 4.2 -> 3.0 s with
  // none); in the 1 km city, where it is large, they still pay.
  double composition_cost_weight = 4;
};

class CekfBackend : public filters::FilterBackend {
 public:
  explicit CekfBackend(CekfOptions options = {}) : options_(options) {}
  // A copy waits for the source's merge worker (worker_ is copied before
  // the merge it works on); the filter's own worker is done with before its
  // maps go.
  CekfBackend(const CekfBackend&) = default;
  CekfBackend& operator=(const CekfBackend&) = delete;
  ~CekfBackend() override { worker_.join(); }
  std::unique_ptr<FilterBackend> clone() const override { return std::make_unique<CekfBackend>(*this); }

  void reset(const Eigen::Vector3d& pose, const Eigen::Matrix3d& cov) override;
  void predict(const Eigen::Vector3d& delta, const Eigen::Matrix3d& delta_cov) override;
  Eigen::Vector3d pose() const override { return visible().x.head<3>(); }
  Eigen::Matrix3d pose_cov() const override { return visible().p.topLeftCorner<3, 3>(); }
  filters::Vec2 point(int id) const override;
  Eigen::Matrix2d point_cov(int id) const override;
  bool has_point(int id) const override { return top_.count(id) > 0; }
  bool is_current(int id) const override;
  std::vector<int> point_ids() const override;
  void activate(const std::vector<int>& ids) override;
  Eigen::MatrixXd innovation_cov(const std::vector<int>& ids, const Eigen::MatrixXd& h,
                                 const Eigen::MatrixXd& r) const override;
  bool update(const std::vector<int>& ids, const Eigen::VectorXd& innovation, const Eigen::MatrixXd& h,
              const Eigen::MatrixXd& r) override;
  std::vector<int> add_points(const std::vector<filters::Vec2>& means, const Eigen::MatrixXd& g_pose,
                              const Eigen::MatrixXd& c, filters::InitMethod method, double large_variance) override;
  void extend_point(int id, int anchor, double s) override;
  void global_update() override;
  int chain_depth() const override { return static_cast<int>(levels_.size()) - 1; }
  int point_level(int id) const override { return static_cast<int>(levels_.size() - 1 - top_.at(id)); }
  int global_updates() const override { return global_updates_; }
  // One map holding everything, or the full map under an empty visible map.
  bool complete() const override {
    return levels_.size() == 1 || (chain_depth() == 1 && visible().members.empty() && visible().info.is_zero());
  }
  std::size_t state_size() const override;
  void full_state(Eigen::VectorXd& x, Eigen::MatrixXd& p, std::vector<int>& ids) const override;

  // Freezes the visible map into a local map and starts a new one with the
  // pose (done by itself when the visible map outgrows its limit).
  void start_new_visible_map();
  int visible_points() const { return static_cast<int>(visible().members.size()); }
  int moved_up() const { return moved_up_; }
  int max_chain_depth_seen() const { return max_depth_seen_; }
  int visible_maps_started() const { return visible_maps_; }
  int merges() const { return merges_; }
  int compositions() const { return compositions_; }
  int merging_steps() const { return merging_steps_; }  // predictions that did part of a merge
  bool merging() const { return merge_.has_value(); }

 private:
  struct Level {
    std::vector<int> members;                 // point ids, in state order after the pose
    std::unordered_map<int, Eigen::Index> at; // point id -> offset in x
    std::unordered_set<int> from_father;      // members that were in the father's map (moved up)
    Eigen::VectorXd x;                        // pose and members, as of this level's time
    Eigen::MatrixXd p;
    // Of this level's active period: Phi, and the information Psi, theta
    // (in extended precision, see information_sum.hpp). The bottom map has
    // no father to relate to and keeps none (`tracks` false): while it is
    // the visible map the filter is a plain EKF.
    bool tracks = true;
    Eigen::MatrixXd phi;
    InformationSum info;
    Eigen::Index size() const { return x.size(); }
  };
  // A merge's worker reads the oldest map's covariance in place: the chain
  // growing must move its maps, never copy them.
  static_assert(std::is_nothrow_move_constructible_v<Level>);

  Level& visible() { return levels_.back(); }
  const Level& visible() const { return levels_.back(); }
  // P_{i, A0}: point i (in `father`) against `level`'s states at its start.
  Eigen::MatrixXd initial_rows(const Level& father, int id, const Level& level) const;
  // Points from down the chain into the visible map.
  void move_up(const std::vector<int>& ids);
  // Points `ids` (all held by level k's father, none by level k) into level k.
  void bring_into(std::size_t k, const std::vector<int>& ids);
  // Adds points `ids` (2 states each) to a level: their means, covariance
  // against the level's states and among themselves, and rows of Phi.
  void append(Level& level, const std::vector<int>& ids, const Eigen::VectorXd& x, const Eigen::MatrixXd& p_cols,
              const Eigen::MatrixXd& p_block, const Eigen::MatrixXd& phi_rows, bool from_father);
  std::vector<Eigen::Index> state_indices(const Level& level, const std::vector<int>& ids) const;
  void maybe_freeze();
  // The whole state at the current time, from the chain (the global update).
  Level collapse() const;
  // What folding `son` into its `father` starts from: B (the father's points
  // the son does not hold, and their states there), P_{A0,B} (the son's
  // states at its start against B) and the folded map's members and mean;
  // its covariance is still to be filled. P_{A0,B} is zero on the rows of
  // the son's new points (no correlation at its start), so only the others
  // are kept: the pose and the points moved up from the father, `a0_rows`
  // of the son's states. The fold's products are of their number, not of
  // the son's size.
  struct FoldStart {
    std::vector<int> b_ids;
    std::vector<Eigen::Index> b_idx;
    std::vector<Eigen::Index> a0_rows, a0_in_father;
    Eigen::MatrixXd p_a0b;  // a0_rows x B
    Level folded;
  };
  FoldStart fold_start(const Level& father, const Level& son) const;
  // The son folded into its father: the son's states and the father's
  // others, all at the son's end, with their covariance (no matrices).
  Level fold(const Level& father, const Level& son, FoldStart start) const;
  // The members moved up from the father, in the level's order.
  std::vector<int> from_father_ids(const Level& level) const;
  // Points of local maps k and k + 1 together.
  std::size_t union_points(std::size_t k) const;
  // Multiply-adds of composing them.
  double composition_work(std::size_t k) const;
  // Multiply-adds of merging local map k into the oldest map as it is: what
  // composing k - 1 and k saves (one merge takes both in), and so what a
  // composition may cost to pay.
  double merge_work(std::size_t k) const;

  // The oldest two maps folded into one: the first step of the collapse,
  // done a slice of B's columns per prediction while the chain goes on.
  // The fold is of the maps as they were when it began; the root does not
  // change meanwhile, and the son is copied (move-ups may still extend it:
  // what they bring is in the fold's B already).
  struct Merge {
    Level son;
    FoldStart start;             // its `folded` p filled column slice by slice
    LongMatrix psi_e;            // the son's Psi on a0_rows, both triangles
    Eigen::MatrixXd phi_a0;      // the son's Phi, columns a0_rows
    // The slices, from the work per step: each one's first column of B and
    // its number of columns. Slices write apart, so the worker and the scan
    // path may each do some.
    std::vector<Eigen::Index> offsets, widths;
    SliceCounter taken;          // slices begun, by either
    std::size_t steps = 0;       // steps of the filter since the merge began
  };
  // Slice i: its columns of P_AB, and of P_BB from the diagonal down with
  // their mirror. Reads the oldest map's covariance, which does not change
  // while a merge is under way.
  static void merge_slice(Merge& m, const Eigen::Ref<const Eigen::MatrixXd>& root_p, std::size_t i);
  // Begins the next slice nobody has begun and does it; false when none is left.
  static bool take_slice(Merge& m, const Eigen::Ref<const Eigen::MatrixXd>& root_p);
  // Local maps `k` and `k + 1` (neither the oldest nor the visible map)
  // as one local map whose matrices relate it to map k's father: the
  // fold of the two gives its states at its end; Phi, Psi and theta
  // compose (theta = theta_k + Phi_s' theta_s, Psi = Psi_k + Phi_s' Psi_s
  // Phi_s, Phi_s the rows of Phi_k at the son's initial states), on the
  // initial states of map k, the only ones they act on.
  Level compose(const Level& father, const Level& son) const;
  void compose_at(std::size_t k);
  // When the chain is too deep: starts merging the oldest two maps if the
  // oldest local map cannot take in its son, then composes the oldest pair
  // of local maps no merge holds that is small and cheap enough.
  void shorten_chain();
  void begin_merge();
  void advance_merge();
  void finish_merge();

  CekfOptions options_;
  std::vector<Level> levels_;            // oldest first; the last is the visible map
  std::unordered_map<int, std::size_t> top_;  // point id -> highest level holding it
  int next_id_ = 0;
  MergeWorker worker_;  // before merge_: a copy waits for the worker before it copies the merge
  std::optional<Merge> merge_;
  int global_updates_ = 0, moved_up_ = 0, max_depth_seen_ = 0, visible_maps_ = 1, merges_ = 0, merging_steps_ = 0,
      compositions_ = 0;
  long steps_ = 0;
};

}  // namespace wallslam::filters
