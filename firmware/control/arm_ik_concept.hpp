#pragma once
// What the loop needs of an arm IK solver (ArmIk), and what a solver with a bounded search
// adds (SlicedIk). Core checks a profile's solver against these, so a wrong one fails with
// the concept's name instead of deep inside a template.

#include <concepts>

#include "firmware/kinematics/arm_spec.hpp"
#include "firmware/kinematics/ik_result.hpp"
#include "firmware/math/pose.hpp"

namespace teleop::control {

/// Built from the arm's description; solve(target_in_torso_link, q_prev) gives an IkResult
/// (nearest pose and a status when the target is not solved); chain() gives the FK and the
/// soft limits the loop clamps to.
template <class Ik, class S>
concept ArmIk = std::constructible_from<Ik, const kinematics::ArmSpec&> &&
    requires(const Ik& ik, const math::Pose<S>& target, const typename Ik::Joints& q,
             std::size_t j) {
  typename Ik::Joints;
  { ik.solve(target, q) } -> std::same_as<kinematics::IkResult<S, kinematics::kArmJoints>>;
  { ik.chain().fk(q) } -> std::convertible_to<math::Pose<S>>;
  { ik.chain().position(q) } -> std::convertible_to<math::Vec3<S>>;
  { ik.chain().lower(j) } -> std::convertible_to<S>;
  { ik.chain().upper(j) } -> std::convertible_to<S>;
};

/// A solver whose search can be bounded: start(target, q_prev, job), resume(job, budget),
/// and has_answer(job) / conclude(job) when the budget ran out (TiagoArmIk).
template <class Ik, class S>
concept SlicedIk = ArmIk<Ik, S> &&
    requires(const Ik& ik, typename Ik::Job& job, const math::Pose<S>& target,
             const typename Ik::Joints& q) {
  ik.start(target, q, job);
  { ik.resume(job, 0) } -> std::same_as<bool>;
  { ik.has_answer(job) } -> std::same_as<bool>;
  ik.conclude(job);
  { job.result() } -> std::convertible_to<kinematics::IkResult<S, kinematics::kArmJoints>>;
};

}  // namespace teleop::control
