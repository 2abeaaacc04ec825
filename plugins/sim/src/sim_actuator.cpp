// Role `actuator`: a Bullet physics simulation of the table (BulletDynamics). Pieces are
// dynamic bodies with mass and friction; the arm's links are kinematic bodies that follow
// the executed trajectory, so a piece moves only when something pushes it, and a bracket
// pulled backwards leaves its piece behind. A fixed physics step makes runs repeatable.
#include <btBulletDynamicsCommon.h>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "bullet_shapes.hpp"
#include "manip/actuator.hpp"
#include "manip/arm_model.hpp"

namespace manip::sim {
namespace {

using bullet_common::toBullet;

// s: at 1e-4 s a motion of a few seconds is tens of thousands of physics steps, about a second.
constexpr double kMinTimeStep = 1e-4;

class Simulator : public Actuator, public ObjectObserver, public Simulation {
 public:
  explicit Simulator(PluginContext& context) : arm_(context.arm) {
    if (!arm_) throw Error("sim needs an arm_model");
    readParameters(context.params);
    q_ = JointVector::Zero(arm_->dof());
    reset(q_, {});
  }

  ~Simulator() override { clear(); }

  void reset(const JointVector& q, const std::vector<ObjectSpec>& objects) override {
    clear();
    // Pools sized for a table, not Bullet's default of 4096 contact manifolds and 4096
    // collision algorithms, which it builds and touches at every reset. Past a pool, Bullet
    // allocates from the heap.
    btDefaultCollisionConstructionInfo pools;
    pools.m_defaultMaxPersistentManifoldPoolSize = 256;
    pools.m_defaultMaxCollisionAlgorithmPoolSize = 256;
    configuration_ = std::make_unique<btDefaultCollisionConfiguration>(pools);
    dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
    world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                       solver_.get(), configuration_.get());
    world_->setGravity(btVector3(0, 0, -9.81));
    addBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btTransform::getIdentity(),
            0.0, false);

    // One kinematic compound body per link, placed by forward kinematics.
    const auto& links = arm_->links();
    link_bodies_.assign(links.size(), nullptr);
    for (size_t link = 0; link < links.size(); ++link) {
      if (links[link].bodies.empty()) continue;
      auto compound = std::make_unique<btCompoundShape>();
      for (const CollisionBody& body : links[link].bodies) {
        children_.push_back(bullet_common::makeConvexShape(body.shape, 0.0, 0.0005));
        compound->addChildShape(toBullet(body.origin), children_.back().get());
      }
      link_bodies_[link] = addBody(std::move(compound), btTransform::getIdentity(), 0.0, link != 0);
    }
    q_ = q;
    placeArm(q_);  // the clock keeps running across scenes, so replays stay in order

    object_names_.clear();
    object_bodies_.clear();
    for (const ObjectSpec& object : objects) {
      // An object off the table's surface (a shelf's board, a table top under z = 0) is held
      // by something the scene does not describe: it stays put.
      const double mass = object.elevation != 0.0 ? 0.0 : piece_density_ * volume(object.shape);
      object_bodies_.push_back(addBody(
          bullet_common::makeConvexShape(object.shape, 0.0, 0.001),
          bullet_common::restingPose(object.shape, object.pose, object.elevation), mass, false));
      object_names_.push_back(object.name);
    }
    // Let the pieces come to rest on the table before anything moves.
    for (int k = 0; k < static_cast<int>(0.1 / time_step_); ++k)
      world_->stepSimulation(time_step_, 0, time_step_);
  }

  ExecutionResult execute(const Trajectory& trajectory) override {
    if (trajectory.points.empty()) return {};
    if (trajectory.points.front().size() != arm_->dof())
      return ExecutionResult::failed("sim: trajectory has the wrong number of joints");
    started_ = std::chrono::steady_clock::now();
    const double duration = trajectory.times.back();
    size_t segment = 0;
    for (double t = 0.0; t <= duration + settle_time_; t += time_step_) {
      if (stopRequested()) {  // the arm stays where it is; the pieces settle as they are
        ExecutionResult stopped = ExecutionResult::failed("stopped on request");
        stopped.stopped = true;
        stopped.joint_state = q_;
        return stopped;
      }
      const double clamped = std::min(t, duration);
      while (segment + 1 < trajectory.times.size() - 1 && trajectory.times[segment + 1] < clamped)
        ++segment;
      if (trajectory.points.size() == 1) {
        q_ = trajectory.points.front();
      } else {
        const double t0 = trajectory.times[segment], t1 = trajectory.times[segment + 1];
        const double s = t1 > t0 ? std::clamp((clamped - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
        q_ = trajectory.points[segment] +
             (trajectory.points[segment + 1] - trajectory.points[segment]) * s;
      }
      placeArm(q_);
      world_->stepSimulation(time_step_, 0, time_step_);
      time_ += time_step_;
      keepPace(t);
      if (callback_ && time_ >= next_frame_) {
        callback_(time_, q_, observeObjects());
        next_frame_ = time_ + 1.0 / record_rate_;
      }
    }
    return {};
  }

  JointVector jointState() override { return q_; }
  ObjectObserver* observer() override { return this; }
  Simulation* simulation() override { return this; }

  std::vector<ObjectState> observeObjects() override {
    std::vector<ObjectState> states;
    for (size_t i = 0; i < object_bodies_.size(); ++i) {
      const btTransform& t = object_bodies_[i]->getWorldTransform();
      const btVector3 x = t.getBasis().getColumn(0);
      states.push_back(
          {object_names_[i], {t.getOrigin().x(), t.getOrigin().y(), std::atan2(x.y(), x.x())}});
    }
    return states;
  }

  void setFrameCallback(FrameCallback callback) override {
    callback_ = std::move(callback);
    next_frame_ = time_;
  }

 private:
  // Each execute() steps the world (duration + settle_time) / time_step times, a few tens of
  // microseconds a step: the bounds keep a run's simulation in seconds to minutes. A frame
  // copies every object's pose, at most once a step.
  void readParameters(PluginParams& params) {
    time_step_ = params.number("time_step", 1.0 / 480.0);
    friction_ = params.number("friction", 0.4);
    piece_density_ = params.number("density", 930.0);  // kg/m^3: a 37 x 30 mm piece, about 30 g
    settle_time_ = params.number("settle_time", 0.3);
    record_rate_ = params.number("record_rate", 30.0);
    real_time_factor_ = params.number("real_time_factor", 0.0);
    params.requireRange(
        "time_step", time_step_, kMinTimeStep, 0.02, " s",
        "every motion is simulated in steps of it: at 1e-4 s the sample move takes about 7 s "
        "to run, and the time grows without bound as the step shrinks");
    params.requireRange("friction", friction_, 0.0, 10.0);
    // Real pieces lie between foam and osmium; far beyond, masses and inertias near 0 or
    // infinity overflow the solver's inverse masses into NaN poses.
    params.requireRange("density", piece_density_, 10.0, 30000.0, " kg/m^3");
    params.requireRange("settle_time", settle_time_, 0.0, 10.0, " s",
                        "it is simulated after every motion");
    params.requireRange("record_rate", record_rate_, 1.0, 1000.0, " frames/s");
    params.requireRange("real_time_factor", real_time_factor_, 0.0, 100.0, "",
                        "0 runs as fast as it can; 1 at the wall clock's pace");
  }

  // With a real-time factor, a motion takes its simulated time (divided by the factor) on the
  // wall clock too: a person watching, or a stop request that should arrive mid-motion.
  void keepPace(double simulated) const {
    if (real_time_factor_ <= 0.0) return;
    std::this_thread::sleep_until(
        started_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(simulated / real_time_factor_)));
  }

  static double volume(const Shape& shape) {
    switch (shape.kind) {
      case Shape::Kind::box:
        return shape.box_size.prod();
      case Shape::Kind::cylinder:
        return 3.141592653589793 * shape.radius * shape.radius * shape.height;
      case Shape::Kind::sphere:
        return 4.0 / 3.0 * 3.141592653589793 * std::pow(shape.radius, 3);
      case Shape::Kind::mesh:
        break;
    }
    Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = -low;
    for (const auto& p : shape.hull_points) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    return (high - low).prod() * 0.5;  // about half its bounding box
  }

  btRigidBody* addBody(std::unique_ptr<btCollisionShape> shape, const btTransform& pose,
                       double mass, bool kinematic) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0.0) shape->calculateLocalInertia(mass, inertia);
    motion_states_.push_back(std::make_unique<btDefaultMotionState>(pose));
    btRigidBody::btRigidBodyConstructionInfo info(mass, motion_states_.back().get(), shape.get(),
                                                  inertia);
    info.m_friction = friction_;
    info.m_rollingFriction = 0.0;
    info.m_restitution = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    if (kinematic) {
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      body->setActivationState(DISABLE_DEACTIVATION);
    } else if (mass > 0.0) {
      body->setActivationState(DISABLE_DEACTIVATION);  // a resting piece must wake when pushed
    }
    world_->addRigidBody(body.get());
    shapes_.push_back(std::move(shape));
    bodies_.push_back(std::move(body));
    return bodies_.back().get();
  }

  void placeArm(const JointVector& q) {
    arm_->linkFrames(q, frames_);
    for (size_t link = 1; link < link_bodies_.size(); ++link)
      if (link_bodies_[link])
        link_bodies_[link]->getMotionState()->setWorldTransform(toBullet(frames_[link]));
    for (size_t link = 0; link < link_bodies_.size(); ++link)
      if (link_bodies_[link] && link == 0)
        link_bodies_[link]->setWorldTransform(toBullet(frames_[0]));
  }

  void clear() {
    if (world_)
      for (auto& body : bodies_) world_->removeRigidBody(body.get());
    bodies_.clear();
    motion_states_.clear();
    shapes_.clear();
    children_.clear();
    world_.reset();
    solver_.reset();
    broadphase_.reset();
    dispatcher_.reset();
    configuration_.reset();
  }

  const ArmModel* arm_;
  double time_step_, friction_, piece_density_, settle_time_, record_rate_, real_time_factor_;
  std::chrono::steady_clock::time_point started_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_, children_;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<btRigidBody*> link_bodies_, object_bodies_;
  std::vector<std::string> object_names_;
  std::vector<Eigen::Isometry3d> frames_;
  JointVector q_;
  double time_ = 0.0, next_frame_ = 0.0;
  FrameCallback callback_;
};

}  // namespace
}  // namespace manip::sim

MANIP_PLUGIN(manip::Actuator, "sim", manip::sim::Simulator)
