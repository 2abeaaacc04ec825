// Role `ik_solver`: numeric inverse kinematics for any serial chain of revolute joints, on
// orocos-kdl's ChainIkSolverPos_LMA. That is Levenberg-Marquardt (K. Levenberg 1944,
// D. W. Marquardt 1963) on the weighted pose error: damped least-squares steps as in C. W.
// Wampler, "Manipulator inverse kinematic solutions based on vector formulations and damped
// least-squares methods" (IEEE Trans. SMC 16, 1986), with the damping adapted at every step.
//
// One run converges to one solution near where it starts, and knows nothing of joint limits.
// So the first run starts from the seed (the seed's branch is found first), the next ones from
// uniform random configurations within the limits, until `max_solutions` distinct solutions
// are found, `max_attempts` runs are spent or `timeout` has passed. Each answer is moved by
// whole turns into the limits (per joint the turn nearest the seed) and checked by the arm
// model's own forward kinematics, not KDL's, before it is kept.
//
// The random starts come from a generator reseeded on every call with `seed`, so the same call
// gives the same answer unless the timeout, rather than max_solutions or max_attempts, ends
// the search.
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/jntarray.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <random>

#include "kdl_chain.hpp"
#include "kdl_ik_options.hpp"
#include "manip/arm_model.hpp"
#include "manip/ik_solver.hpp"

namespace manip::kdl_ik {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// What an answer must meet under the arm model's forward kinematics.
constexpr double kPositionTolerance = 1e-6;     // m
constexpr double kOrientationTolerance = 1e-5;  // rad
// KDL's LMA starts with a damping of 10 in units of the weighted Jacobian's squared singular
// values and lowers it at most threefold a step; for arms about a metre long (singular values
// below 1) that makes the first steps tiny. Weighting the error tenfold starts it nearer the
// Gauss-Newton step: about 15 instead of 19 steps a run on the six-axis arm.
constexpr double kWeightScale = 10.0;
// Rotation error counts as much as the translation it makes at a metre, which keeps the step
// well scaled in both on arms of that size.
constexpr double kRotationWeight = 1.0;
// LMA's own stopping bound on the unweighted error, far inside the tolerances above, so that a
// converged run passes the check; its last steps are quadratic, so this costs one step.
constexpr double kSolverPrecision = 1e-10;
// Two answers closer than this (largest joint difference, rad) are the same solution.
constexpr double kSameSolution = 1e-4;
constexpr double kLimitSlack = 1e-12;  // rad: rounding at a limit is not a violation

// How one run's answer fared.
enum class Outcome { accepted, outside_limits, missed_goal };

class KdlIk : public IkSolver {
 public:
  explicit KdlIk(PluginContext& context)
      : arm_(requireArm(context)),
        options_(IkOptions::fromParams(context.params)),
        chain_(chainOf(arm_)),
        reach_(toolReach(arm_)),
        start_(chain_.getNrOfJoints()),
        answer_(chain_.getNrOfJoints()) {
    if (arm_.dof() > kMaxJoints)
      throw Error("kdl_ik: at most " + std::to_string(kMaxJoints) + " joints are supported");
    const int dof = arm_.dof();
    lower_.resize(dof);
    upper_.resize(dof);
    for (int j = 0; j < dof; ++j) {
      lower_[j] = arm_.joints()[static_cast<std::size_t>(j)].lower;
      upper_[j] = arm_.joints()[static_cast<std::size_t>(j)].upper;
    }
    middle_ = 0.5 * (lower_ + upper_);
    // KDL keeps a reference to the chain: chain_ is a member declared before the solvers.
    const double w = kRotationWeight;
    Eigen::Matrix<double, 6, 1> pose_weights, position_weights;
    pose_weights << 1.0, 1.0, 1.0, w, w, w;
    position_weights << 1.0, 1.0, 1.0, 0.0, 0.0, 0.0;  // any orientation will do
    pose_weights *= kWeightScale;
    position_weights *= kWeightScale;
    const double precision = kSolverPrecision * kWeightScale;  // LMA bounds the weighted error
    pose_solver_ = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain_, pose_weights, precision,
                                                               options_.max_iterations);
    position_solver_ = std::make_unique<KDL::ChainIkSolverPos_LMA>(
        chain_, position_weights, precision, options_.max_iterations);
  }

  // A spatial solver takes 3-D goals (solvePose).
  void solve(const PlanarPose& tool, IkSolutions& out) const override {
    (void)tool;
    out.count = 0;
    out.failure = IkFailure::unsupported_goal;
  }

  void solvePose(const PoseGoal& goal, const JointVector& seed, IkSolutions& out) const override {
    out.count = 0;
    out.failure = IkFailure::none;
    const std::optional<Eigen::Isometry3d> target = targetFrame(goal);
    if (!target) {
      out.failure = IkFailure::invalid_target;
      return;
    }
    if (target->translation().norm() > reach_ + kPositionTolerance) {
      out.failure = IkFailure::too_far;
      return;
    }
    const bool usable_seed = seed.size() == arm_.dof() && seed.allFinite();
    const JointVector& start = usable_seed ? seed : middle_;
    {
      // One solver workspace, allocated once and shared, so calls take turns.
      const std::lock_guard lock(mutex_);
      search(*target, goal.position_only, start, out);
    }
    sortNearest(out, start);
  }

 private:
  static const ArmModel& requireArm(const PluginContext& context) {
    if (!context.arm) throw Error("kdl_ik needs an arm_model");
    return *context.arm;
  }

  // The goal as a frame, or nothing when it is not a finite pose.
  static std::optional<Eigen::Isometry3d> targetFrame(const PoseGoal& goal) {
    if (!goal.position.allFinite()) return std::nullopt;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = goal.position;
    if (goal.position_only) return target;
    const double norm = goal.orientation.norm();
    if (!std::isfinite(norm) || norm < 1e-9) return std::nullopt;
    target.linear() = goal.orientation.normalized().toRotationMatrix();
    return target;
  }

  void search(const Eigen::Isometry3d& target, bool position_only, const JointVector& seed,
              IkSolutions& out) const {
    KDL::ChainIkSolverPos_LMA& solver = position_only ? *position_solver_ : *pose_solver_;
    const KDL::Frame goal = toKdl(target);
    std::mt19937_64 random(options_.seed);  // reseeded: the same call, the same starts
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.timeout);
    const int dof = arm_.dof();
    bool any_outside_limits = false;
    for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
      if (attempt > 0 && std::chrono::steady_clock::now() > deadline) break;
      for (int j = 0; j < dof; ++j)
        start_(static_cast<unsigned>(j)) =
            attempt == 0 ? seed[j]
                         : std::uniform_real_distribution<double>(lower_[j], upper_[j])(random);
      solver.CartToJnt(start_, goal, answer_);  // its status is moot: the answer is checked
      JointVector q(dof);
      switch (judge(target, position_only, seed, q)) {
        case Outcome::outside_limits:
          any_outside_limits = true;
          continue;
        case Outcome::missed_goal:
          continue;
        case Outcome::accepted:
          break;
      }
      if (!isNew(q, out)) continue;
      out.q[out.count] = q;
      out.branch[out.count] = 0;  // a numeric solver does not know the arm's branches
      if (++out.count == options_.max_solutions) break;
    }
    if (out.count == 0)
      out.failure = any_outside_limits ? IkFailure::joint_limits : IkFailure::not_converged;
  }

  // Moves the run's answer into the limits as `q` and checks it against the goal.
  Outcome judge(const Eigen::Isometry3d& target, bool position_only, const JointVector& seed,
                JointVector& q) const {
    for (int j = 0; j < arm_.dof(); ++j) {
      const std::optional<double> angle =
          intoLimits(answer_(static_cast<unsigned>(j)), seed[j], lower_[j], upper_[j]);
      if (!angle)
        return std::isfinite(answer_(static_cast<unsigned>(j))) ? Outcome::outside_limits
                                                                : Outcome::missed_goal;
      q[j] = *angle;
    }
    const Eigen::Isometry3d reached = arm_.toolFrame(q);
    if ((reached.translation() - target.translation()).norm() > kPositionTolerance)
      return Outcome::missed_goal;
    if (!position_only &&
        Eigen::Quaterniond(reached.linear()).angularDistance(Eigen::Quaterniond(target.linear())) >
            kOrientationTolerance)
      return Outcome::missed_goal;
    return Outcome::accepted;
  }

  // `angle` plus the whole number of turns nearest `near` that lies within [lower, upper], if
  // one does.
  static std::optional<double> intoLimits(double angle, double near, double lower, double upper) {
    if (!std::isfinite(angle)) return std::nullopt;
    angle += kTwoPi * std::round((near - angle) / kTwoPi);
    if (angle < lower) angle += kTwoPi * std::ceil((lower - kLimitSlack - angle) / kTwoPi);
    if (angle > upper) angle -= kTwoPi * std::ceil((angle - upper - kLimitSlack) / kTwoPi);
    if (angle < lower - kLimitSlack || angle > upper + kLimitSlack) return std::nullopt;
    return std::clamp(angle, lower, upper);
  }

  static bool isNew(const JointVector& q, const IkSolutions& found) {
    for (int s = 0; s < found.count; ++s)
      if ((found.q[s] - q).cwiseAbs().maxCoeff() < kSameSolution) return false;
    return true;
  }

  const ArmModel& arm_;
  const IkOptions options_;
  const KDL::Chain chain_;
  const double reach_;  // m, of the tool frame from the base origin
  JointVector lower_, upper_, middle_;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> pose_solver_;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> position_solver_;  // rotation weighted zero
  mutable KDL::JntArray start_, answer_;  // the solvers' in- and output, allocated once
  mutable std::mutex mutex_;
};

}  // namespace
}  // namespace manip::kdl_ik

MANIP_PLUGIN(manip::IkSolver, "kdl_ik", manip::kdl_ik::KdlIk)
