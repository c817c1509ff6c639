#pragma once
// The state of one TIAGo IK solve between its steps (TiagoArmIk::start / resume / conclude,
// and the steps of tiago_ik_search.hpp): everything a search stage carries from one step to
// the next, owned by the caller so that a solve can be cut into slices that continue on a
// later call (a later tick), and so that the stages' candidates are not on the stack.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/kinematics/ik_result.hpp"
#include "firmware/kinematics/tiago_ik_detail.hpp"
#include "firmware/kinematics/tiago_ik_q1_grid.hpp"

namespace teleop::kinematics {

template <class S>
class TiagoArmIk;

namespace tiago_ik_detail {
template <class S>
class Search;
template <class S>
struct Refine;
template <class S>
struct Singular;
}  // namespace tiago_ik_detail

/// One solve in progress (TiagoArmIk::start, then resume until it returns true, or conclude).
/// Everything a search stage carries from one step to the next lives here, so that the work
/// can be cut into slices that end at any step and continue on a later call: a solve cut
/// into slices returns exactly the bits of the same solve done in one call. The members
/// are the solver's; the caller only keeps the object (off the stack, if it likes) and
/// reads result().
template <class S>
class TiagoIkJob {
 public:
  /// No solve started, or its answer was read: resume has nothing to do.
  bool idle() const noexcept { return stage_ == Stage::kIdle; }
  /// The answer, once resume has returned true or conclude has run.
  const IkResult<S, 7>& result() const noexcept { return result_; }

 private:
  friend class TiagoArmIk<S>;
  friend class tiago_ik_detail::Search<S>;
  friend struct tiago_ik_detail::Refine<S>;
  friend struct tiago_ik_detail::Singular<S>;
  using Candidate = tiago_ik_detail::Candidate<S>;
  using Joints = std::array<S, 7>;
  using Row = std::array<S, tiago_ik_detail::kBranches>;

  enum class Stage : std::uint8_t {
    kIdle,      ///< nothing to do
    kWarm,      ///< stage 1
    kBestAt,    ///< the best candidate at the elbow's best q1 (target out of the elbow's reach)
    kLocal,     ///< stage 2
    kScan,      ///< stage 3
    kRank,      ///< stage 4: the grid walked for local maxima of the score
    kGolden,    ///< stage 4: golden-section refinement of the best maxima
    kSingular,  ///< stage 3b: q1 moved onto the wrist singularity (tiago_ik_singular.hpp)
    kPolish,    ///< stage 3b: DLS polish of its split answer
    kNearest,   ///< stage 5: DLS iterations
    kDone,      ///< result_ holds the answer
  };

  /// The best few (score, q1, branch) local maxima, sorted by score, for stage 4.
  struct Ranked {
    static constexpr std::size_t kCapacity = 16;
    std::array<S, kCapacity> score{};
    std::array<std::uint8_t, kCapacity> sample{};  ///< grid index (scan_intervals <= 128)
    std::array<std::uint8_t, kCapacity> branch{};
    std::size_t count = 0;
    void offer(S sc, std::uint8_t at, std::uint8_t b) noexcept {
      std::size_t i = count;
      if (count == kCapacity) {
        i = kCapacity - 1;
        if (!(sc > score[i])) {
          return;
        }
      } else {
        ++count;
      }
      score[i] = sc;
      sample[i] = at;
      branch[i] = b;
      for (; i > 0 && score[i] > score[i - 1]; --i) {
        const S ts = score[i];
        score[i] = score[i - 1];
        score[i - 1] = ts;
        const std::uint8_t tq = sample[i];
        sample[i] = sample[i - 1];
        sample[i - 1] = tq;
        const std::uint8_t tb = branch[i];
        branch[i] = branch[i - 1];
        branch[i - 1] = tb;
      }
    }
  };

  /// The 8 branches at one q1: the elbow stage, then each elbow solution's 4 branches.
  struct Sample {
    tiago_ik_detail::ElbowStage<S> elbow{};
    std::array<Candidate, tiago_ik_detail::kBranches> all{};
    S q1{};
    int next = 0;  ///< 0: the elbow stage; 1, 2: elbow solution 0, 1; 3: done
    int complete = 0;
  };

  /// Golden-section maximisation of one branch's score (stage 4).
  struct Golden {
    S a{}, b{}, x1{}, x2{};
    Candidate c1{}, c2{}, best{};
    int step = -1;  ///< -1: the bracket is not evaluated yet
    std::uint8_t branch = 0;
  };

  Stage stage_ = Stage::kIdle;
  math::Pose<S> goal_{};
  tiago_ik_detail::WristTarget<S> target_{};
  Joints seed_{};
  bool tracking_ = false;
  int spent_ = 0;  ///< branch evaluations (config max_evaluations bounds stages 3-4)
  int k_ = 0;      ///< the stage's loop index
  int side_ = 0;   ///< local: 0 for +q1, 1 for -q1
  bool have_ = false;
  S best_d_{};  ///< local: the pulled answer's distance; scan: the nearest one's
  Candidate warm_{}, best_any_{}, found_{};
  Sample sample_{};
  Ranked ranked_{};
  std::array<Row, 2> window_{};  ///< rank: scores of samples k - 2 and k - 1
  std::array<bool, tiago_ik_detail::kBranches> window_partial_{};  ///< of sample k - 1
  std::size_t refine_ = 0;  ///< golden: the ranked pair being refined
  std::size_t refine_count_ = 0;
  Golden golden_{};
  tiago_ik_detail::ElbowReach<S> elbow_{};  ///< warm: the elbow's reach over q1
  tiago_ik_detail::Q1Grid<S> grid_{};       ///< scan, rank: the q1 samples
  /// The grid sample nearest the wrist singularity of each arm branch (branch & 3) with
  /// joints 1-4 and 6 feasible, for the singular stage: its squared sine (1: none) and q1.
  std::array<S, 4> sing_sin2_{};
  std::array<S, 4> sing_q1_{};
  int sing_tried_ = 0;          ///< singular: candidates refined so far
  bool polish_refine_ = false;  ///< the polish came from stage 4 (else from the singular stage)
  Joints dls_q_{};
  int dls_iteration_ = 0;
  IkResult<S, 7> result_{};
};

}  // namespace teleop::kinematics
