// kOutOfReach is a claim: "no configuration inside the limits reaches this position". For
// every profile's solver (both arms) and every answer it reports kOutOfReach, the
// independent dense search (dense_reach_search.hpp, FK only) must find no in-limit
// configuration within the solver's position tolerance, and the nearest pose the solver
// returns must be no farther from the target than the search's best plus kNearestMarginM
// plus twice the wrist-to-tool bound (a solver keeps the target orientation when out of
// reach, so it places the wrist, not the tool point, as near as it can: see
// dense_reach::wrist_to_tool_bound_m).
// Targets: positions on shells around the shoulder from 5 cm to 20 cm beyond reach with
// random orientations, and a subsample of the hard families (tests/kinematics/
// hard_targets.hpp, every one reachable). Cold solves (seed = mid-range joints), double.
// A few seconds at TELEOP_TEST_SCALE = 1.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "firmware/kinematics/g1_ik.hpp"
#include "firmware/kinematics/srs_ik.hpp"
#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/kinematics/dense_reach_search.hpp"
#include "tests/kinematics/hard_targets.hpp"
#include "tests/kinematics/test_support.hpp"

namespace teleop::kinematics {
namespace {

namespace dr = dense_reach;
namespace ht = hard_targets;

/// Slack on the nearest pose beyond the orientation-kept bound [m].
constexpr double kNearestMarginM = 1e-3;

/// A uniformly random rotation (normalised Gaussian quaternion).
math::Mat3<double> random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

/// Targets on shells around joint 2's origin (the shoulder), radii uniform from 5 cm to
/// 20 cm beyond the farthest tool point of the dense search's samples.
std::vector<math::Pose<double>> shell_targets(const dr::Chain& c, int count, std::uint64_t seed) {
  std::array<math::Pose<double>, 8> f;
  c.frames(dr::Joints{}, f);
  const math::Vec3<double> shoulder = f[1].translation;
  double reach = 0.0;
  for (unsigned k = 0; k < 4096U; ++k) {
    reach = std::max(reach, (c.position(dr::halton_joints(c, k)) - shoulder).norm());
  }
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> radius(0.05, reach + 0.2);
  std::vector<math::Pose<double>> out;
  for (int k = 0; k < count; ++k) {
    math::Vec3<double> d(n(rng), n(rng), n(rng));
    d.normalize();
    math::Pose<double> p;
    p.rotation = random_rotation(rng);
    p.translation = shoulder + d * radius(rng);
    out.push_back(p);
  }
  return out;
}

struct Tally {
  int targets = 0;
  int out_of_reach = 0;
  int false_claims = 0;      ///< kOutOfReach, but the search reaches the position
  int far_from_nearest = 0;  ///< kOutOfReach, answer worse than the search's best + margin
};

/// Solves every target cold; checks every kOutOfReach answer against the dense search.
template <class Ik>
void check(const Ik& ik, const dr::Chain& chain, const std::vector<math::Pose<double>>& targets,
           const char* what, Tally& t) {
  const std::array<double, 7> mid = testing::mid_range(chain);
  const double tol = ik.tolerance().position_m;
  const double margin = 2.0 * dr::wrist_to_tool_bound_m(chain) + kNearestMarginM;
  dr::Options opt;
  opt.samples = testing::scaled(4096);
  opt.stop_m = 0.5 * tol;
  for (const math::Pose<double>& target : targets) {
    ++t.targets;
    const IkResult<double, 7> r = ik.solve(target, mid);
    if (r.status != IkStatus::kOutOfReach) {
      continue;
    }
    ++t.out_of_reach;
    const dr::Result s = dr::min_position_error(chain, target.translation, opt);
    const bool false_claim = s.min_error_m <= tol;
    const bool far = r.position_error_m > s.min_error_m + margin;
    t.false_claims += false_claim ? 1 : 0;
    t.far_from_nearest += far ? 1 : 0;
    if ((false_claim || far) && t.false_claims + t.far_from_nearest <= 5) {
      ADD_FAILURE() << what << ": kOutOfReach at (" << target.translation.transpose()
                    << "): solver error " << r.position_error_m << " m, dense search "
                    << s.min_error_m << " m (tolerance " << tol << ", margin " << margin << ")";
    }
  }
}

template <class Ik>
void prove(const robots::RobotSpec& spec, const char* profile) {
  for (const std::size_t side : {robots::kLeft, robots::kRight}) {
    const Ik ik(spec.arms[side]);
    const dr::Chain chain(spec.arms[side]);
    Tally shell;
    check(ik, chain, shell_targets(chain, testing::scaled(150), 0x5E11 + side), "shell", shell);
    Tally hard;
    for (const ht::Family f : ht::kFamilies) {
      const ht::TargetFamily family = ht::make_family(chain, f);
      const std::size_t want = static_cast<std::size_t>(testing::scaled(400));
      const std::size_t stride = std::max<std::size_t>(1, family.pose.size() / want);
      std::vector<math::Pose<double>> sub;
      for (std::size_t k = 0; k < family.pose.size(); k += stride) {
        sub.push_back(family.pose[k]);
      }
      check(ik, chain, sub, ht::family_name(f), hard);
    }
    std::printf(
        "[ proof ] %s %s: shell %d targets, %d kOutOfReach (%d false, %d far); hard %d "
        "targets, %d kOutOfReach (%d false, %d far)\n",
        profile, side == robots::kLeft ? "left" : "right", shell.targets, shell.out_of_reach,
        shell.false_claims, shell.far_from_nearest, hard.targets, hard.out_of_reach,
        hard.false_claims, hard.far_from_nearest);
    EXPECT_EQ(shell.false_claims, 0) << profile << " side " << side;
    EXPECT_EQ(shell.far_from_nearest, 0) << profile << " side " << side;
    EXPECT_EQ(hard.false_claims, 0) << profile << " side " << side;
    EXPECT_EQ(hard.far_from_nearest, 0) << profile << " side " << side;
    // Shells reach 20 cm beyond the arm: some answers must be out of reach, or the test
    // proves nothing.
    EXPECT_GT(shell.out_of_reach, 0) << profile << " side " << side;
  }
}

TEST(DenseReachSearch, ReachesEveryInLimitPose_WhenTargetsAreFkOfRandomJoints) {
  const dr::Chain chain(robots::kG1Spec.arms[robots::kRight]);
  std::mt19937_64 rng(0xD3);
  for (int k = 0; k < testing::scaled(40); ++k) {
    const std::array<double, 7> q = testing::random_joints(chain, rng);
    const dr::Result s = dr::min_position_error(chain, chain.position(q));
    EXPECT_LE(s.min_error_m, 1e-12);
    EXPECT_TRUE(chain.within_limits(s.q));
  }
}

TEST(DenseReachSearch, FindsTheStretchedArm_WhenTargetIsBeyondReach) {
  // GIVEN a target 0.2 m beyond the farthest sampled tool point along the same ray.
  const dr::Chain chain(robots::kSrsSpec.arms[robots::kRight]);
  std::array<math::Pose<double>, 8> f;
  chain.frames(dr::Joints{}, f);
  const math::Vec3<double> shoulder = f[1].translation;
  const math::Vec3<double> far = chain.position(dr::Joints{});
  const math::Vec3<double> dir = (far - shoulder).normalized();
  double reach = 0.0;
  for (unsigned k = 0; k < 4096U; ++k) {
    reach = std::max(reach, (chain.position(dr::halton_joints(chain, k)) - shoulder).norm());
  }
  const math::Vec3<double> target = shoulder + dir * (reach + 0.2);
  // WHEN searched THEN the best error is about 0.2 m (at most: the sampled reach is a lower
  // bound on the true one) and comes from an in-limit configuration.
  const dr::Result s = dr::min_position_error(chain, target);
  EXPECT_GT(s.min_error_m, 0.15);
  EXPECT_LE(s.min_error_m, 0.2 + 1e-9);
  EXPECT_TRUE(chain.within_limits(s.q));
}

TEST(OutOfReachProof, SrsClaimsOnlyTrulyUnreachablePositions) {
  prove<SrsArmIk<double>>(robots::kSrsSpec, "srs");
}

TEST(OutOfReachProof, G1ClaimsOnlyTrulyUnreachablePositions) {
  prove<G1ArmIk<double>>(robots::kG1Spec, "g1");
}

TEST(OutOfReachProof, TiagoClaimsOnlyTrulyUnreachablePositions) {
  prove<TiagoArmIk<double>>(robots::kTiagoSpec, "tiago");
}

}  // namespace
}  // namespace teleop::kinematics
