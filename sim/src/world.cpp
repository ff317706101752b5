// The Bullet side of the simulator: bodies from the scene's meshes, the differential-drive robot
// on hinge motors, contact and hazard events, odometry and anomaly counting.
#include "glassbot/sim/world.hpp"

#include <BulletCollision/CollisionDispatch/btGhostObject.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include "footprint.hpp"
#include "glassbot/error.hpp"
#include "glassbot/named_fields.hpp"

namespace glassbot::sim {
namespace {

// collision groups: robot parts never collide with each other, only with the environment
constexpr int kGroupRobot = 1 << 6;
constexpr int kGroupEnv = 1 << 7;
constexpr int kUserRobot = -2;  // user index of robot bodies; >= 0 is a Scene::objects index
constexpr int kUserFloor = -3;

// robot proportions the scene file does not give, relative to the wheel radius or chassis
constexpr double kChassisClearancePerRadius = 0.6;  // chassis bottom above the floor
constexpr double kCasterRadiusPerRadius = 0.5;
constexpr double kChassisBackOffset = 0.15;  // of its length: centre of mass behind the axle
constexpr double kFrontCasterGap = 0.004;   // m: front ball only touches when pitching forward
constexpr double kCasterMass = 0.1;         // kg

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d FromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), ToBt(X.translation()));
}

Eigen::Isometry3d FromBt(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = FromBt(X.getOrigin());
  return out;
}

double YawOf(const Eigen::Isometry3d& X) { return std::atan2(X.linear()(1, 0), X.linear()(0, 0)); }

bool IsFinite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

}  // namespace

void WorldOptions::Validate() const {
  const OptionCheck require{"world"};
  require(std::isfinite(step_hz) && step_hz >= 60 && step_hz <= 2000, "step_hz", "in [60, 2000]",
          step_hz);
  require(solver_iterations >= 1 && solver_iterations <= 200, "solver_iterations", "in [1, 200]",
          solver_iterations);
  for (auto [value, name] : {std::pair{floor_friction, "floor_friction"},
                             std::pair{wheel_friction, "wheel_friction"},
                             std::pair{caster_friction, "caster_friction"},
                             std::pair{obstacle_friction, "obstacle_friction"}})
    require(std::isfinite(value) && value >= 0 && value <= 2, name, "in [0, 2]", value);
  require(std::isfinite(max_wheel_accel) && max_wheel_accel > 0, "max_wheel_accel", "> 0",
          max_wheel_accel);
  require(std::isfinite(odometry_noise) && odometry_noise >= 0 && odometry_noise <= 0.5,
          "odometry_noise", "in [0, 0.5]", odometry_noise);
  require(std::isfinite(world_radius_m) && world_radius_m > 0, "world_radius_m", "> 0",
          world_radius_m);
  require(std::isfinite(min_impulse) && min_impulse >= 0, "min_impulse", ">= 0", min_impulse);
}

struct World::Impl {
  // one scene object as the physics sees it
  struct Body {
    int object = -1;
    bool dynamic = false;
    bool hazard = false;
    bool collider = false;                   // takes part in contacts at all
    Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();  // body frame in the object frame
    btCollisionObject* bt = nullptr;         // owned below
    internal::Polygon footprint;             // static: world footprint; dynamic: computed on demand
    std::vector<Eigen::Vector3d> p_O;        // dynamic: mesh vertices, object frame
    bool left_world = false;
  };

  const scenes::Scene& scene;
  WorldOptions options;
  std::mt19937_64 rng;
  double dt;

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btMotionState>> motion_states;
  std::vector<std::unique_ptr<btCollisionObject>> objects;  // rigid bodies and ghosts
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;
  std::vector<Body> bodies;  // one per Scene::objects entry

  // the robot
  btRigidBody* chassis = nullptr;
  btRigidBody* wheel[2] = {nullptr, nullptr};  // 0 = left, 1 = right
  btHingeConstraint* hinge[2] = {nullptr, nullptr};
  std::vector<btRigidBody*> robot_parts;
  std::vector<bool> robot_left_world;
  Eigen::Isometry3d X_RB = Eigen::Isometry3d::Identity();  // chassis body in the robot frame
  internal::Polygon robot_footprint_R;                     // robot footprint, robot frame
  std::vector<internal::Polygon> floor_footprints;         // of the floor objects, world
  double robot_top = 0.0;
  double max_wheel_impulse = 0.0;
  double target_speed[2] = {0.0, 0.0};  // commanded wheel speeds (rad/s, + = forward)
  double motor_speed[2] = {0.0, 0.0};   // ramped motor targets

  State state;
  long steps = 0;
  std::vector<int> touching;  // per object: index into state.collisions of the ongoing contact, or -1

  Impl(const scenes::Scene& s, WorldOptions o, std::uint64_t seed)
      : scene(s), options(o), rng(seed), dt(1.0 / o.step_hz) {
    world.setGravity(btVector3(0, 0, -9.81));
    world.getSolverInfo().m_numIterations = options.solver_iterations;
    AddFloor();
    BuildRobot();
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) AddObject(i);
    CheckPlacement();
    touching.assign(scene.objects.size(), -1);
    UpdateState();
  }

  ~Impl() {
    for (auto& c : constraints) world.removeConstraint(c.get());
    for (auto& o : objects) {
      if (auto* rb = btRigidBody::upcast(o.get())) world.removeRigidBody(rb);
      else world.removeCollisionObject(o.get());
    }
  }

  btRigidBody* AddRigidBody(std::unique_ptr<btCollisionShape> shape, double mass,
                            const btTransform& X_WB, double friction, int group, int mask,
                            int user) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    auto motion = std::make_unique<btDefaultMotionState>(X_WB);
    btRigidBody::btRigidBodyConstructionInfo info(mass, motion.get(), shape.get(), inertia);
    info.m_friction = friction;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(user);
    btRigidBody* raw = body.get();
    world.addRigidBody(raw, group, mask);
    shapes.push_back(std::move(shape));
    motion_states.push_back(std::move(motion));
    objects.push_back(std::move(body));
    return raw;
  }

  void AddFloor() {
    AddRigidBody(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), 0.0,
                 btTransform::getIdentity(), options.floor_friction, kGroupEnv,
                 kGroupRobot | kGroupEnv, kUserFloor);
  }

  void BuildRobot() {
    const scenes::RobotSpec& spec = scene.robot;
    auto bad = [&](bool ok, const char* key, double value) {
      if (ok) return;
      std::ostringstream out;
      out << scene.source_path << ": robot." << key << " = " << value << " is not valid";
      throw Error(out.str());
    };
    const double r = spec.wheel_radius;
    bad(std::isfinite(r) && r > 0.005 && r < 1.0, "wheel_radius", r);
    bad(std::isfinite(spec.track_width) && spec.track_width > 2.0 * r,
        "track_width", spec.track_width);
    for (int k = 0; k < 3; ++k)
      bad(std::isfinite(spec.chassis_size[k]) && spec.chassis_size[k] > 0.01, "chassis_size",
          spec.chassis_size[k]);
    bad(std::isfinite(spec.chassis_mass) && spec.chassis_mass > 0, "chassis_mass",
        spec.chassis_mass);
    bad(std::isfinite(spec.wheel_mass) && spec.wheel_mass > 0, "wheel_mass", spec.wheel_mass);
    bad(std::isfinite(spec.max_wheel_speed) && spec.max_wheel_speed > 0, "max_wheel_speed",
        spec.max_wheel_speed);
    bad(std::isfinite(spec.max_wheel_torque) && spec.max_wheel_torque > 0, "max_wheel_torque",
        spec.max_wheel_torque);

    const Eigen::Vector3d size = spec.chassis_size;
    const double clearance = kChassisClearancePerRadius * r;
    const double rc = kCasterRadiusPerRadius * r;
    const double cx = -kChassisBackOffset * size.x();
    X_RB.translation() = Eigen::Vector3d(cx, 0.0, clearance + size.z() / 2);
    robot_top = clearance + size.z();
    const Eigen::Isometry3d X_WR = scenes::Scene::RobotPose(spec.start);
    const int mask = kGroupEnv;

    chassis = AddRigidBody(std::make_unique<btBoxShape>(ToBt(size / 2)), spec.chassis_mass,
                           ToBt(X_WR * X_RB), options.obstacle_friction, kGroupRobot, mask,
                           kUserRobot);
    robot_parts.push_back(chassis);

    // wheels turn about the robot's y axis, driven by hinge motors
    const double width = 2.0 * r;
    for (int side = 0; side < 2; ++side) {
      const double y = (side == 0 ? 0.5 : -0.5) * spec.track_width;
      Eigen::Isometry3d X_RW = Eigen::Isometry3d::Identity();
      X_RW.translation() = Eigen::Vector3d(0.0, y, r);
      // a sphere touches the floor in one point right under the axle, so the effective track
      // is exact; a cylinder's contacts jump between its rim edges and make odometry drift
      wheel[side] = AddRigidBody(std::make_unique<btSphereShape>(r), spec.wheel_mass,
                                 ToBt(X_WR * X_RW), options.wheel_friction, kGroupRobot, mask,
                                 kUserRobot);
      const Eigen::Vector3d pivot_B = X_RB.inverse() * X_RW.translation();
      auto h = std::make_unique<btHingeConstraint>(*chassis, *wheel[side], ToBt(pivot_B),
                                                   btVector3(0, 0, 0), btVector3(0, 1, 0),
                                                   btVector3(0, 1, 0));
      hinge[side] = h.get();
      world.addConstraint(h.get(), true);
      constraints.push_back(std::move(h));
      robot_parts.push_back(wheel[side]);
    }
    max_wheel_impulse = spec.max_wheel_torque * dt;

    // casters: balls on ball joints, rear one on the floor, front one a hair above it
    for (int front = 0; front < 2; ++front) {
      const double x = front ? cx + size.x() / 2 - rc : cx - size.x() / 2 + rc;
      const double z = front ? rc + kFrontCasterGap : rc;
      Eigen::Isometry3d X_RK = Eigen::Isometry3d::Identity();
      X_RK.translation() = Eigen::Vector3d(x, 0.0, z);
      btRigidBody* ball = AddRigidBody(std::make_unique<btSphereShape>(rc), kCasterMass,
                                       ToBt(X_WR * X_RK), options.caster_friction, kGroupRobot,
                                       mask, kUserRobot);
      auto joint = std::make_unique<btPoint2PointConstraint>(
          *chassis, *ball, ToBt(Eigen::Vector3d(X_RB.inverse() * X_RK.translation())),
          btVector3(0, 0, 0));
      world.addConstraint(joint.get(), true);
      constraints.push_back(std::move(joint));
      robot_parts.push_back(ball);
    }
    for (btRigidBody* part : robot_parts) part->setActivationState(DISABLE_DEACTIVATION);
    robot_left_world.assign(robot_parts.size(), false);

    const double half_l = size.x() / 2, half_w = std::max(size.y(), spec.track_width + width) / 2;
    robot_footprint_R = {{cx - half_l, -half_w}, {cx + half_l, -half_w}, {cx + half_l, half_w},
                         {cx - half_l, half_w}};

    state.odometry = spec.start;
  }

  // The robot footprint at a planar pose, in the world.
  internal::Polygon RobotFootprint(const Eigen::Isometry3d& X_WR) const {
    internal::Polygon robot;
    for (const Eigen::Vector2d& p : robot_footprint_R)
      robot.push_back((X_WR * Eigen::Vector3d(p.x(), p.y(), 0.0)).head<2>());
    return robot;
  }

  // A robot that starts inside a solid object or off the floor, and a goal inside a solid, are
  // mistakes in the scene (or a sweep's sample), not episodes: refused with the key and the
  // value. Hazards are not solid: a start on a spill is an episode that enters it at once. A goal
  // beyond the floor is only far (the physics floor is an endless plane), as is one without
  // floor objects.
  void CheckPlacement() const {
    const scenes::RobotSpec& spec = scene.robot;
    const internal::Polygon robot = RobotFootprint(scenes::Scene::RobotPose(spec.start));
    const internal::Polygon goal = {scene.goal.position};
    std::ostringstream start, at;
    start << scene.source_path << ": robot.start: {x: " << spec.start.x << ", y: " << spec.start.y
          << ", yaw: " << spec.start.yaw * 180.0 / std::numbers::pi << "}";
    at << scene.source_path << ": goal.position: [" << scene.goal.position.x() << ", "
       << scene.goal.position.y() << "]";
    for (const Body& body : bodies) {
      if (!body.collider || body.hazard || body.footprint.empty()) continue;
      const std::string& name = scene.objects[body.object].name;
      if (internal::PolygonDistance(robot, body.footprint) <= 0.0)
        throw Error(start.str() + " puts the robot inside '" + name +
                    "' (their footprints overlap); move the start or the object");
      if (internal::PolygonDistance(goal, body.footprint) <= 0.0)
        throw Error(at.str() + " is inside '" + name + "': no robot can reach it");
    }
    if (floor_footprints.empty()) return;
    const auto on_floor = [&](const internal::Polygon& points) {
      for (const internal::Polygon& floor : floor_footprints) {
        bool all = true;
        for (const Eigen::Vector2d& p : points)
          all = all && internal::PolygonDistance({p}, floor) <= 0.0;
        if (all) return true;
      }
      return false;
    };
    if (!on_floor(robot)) throw Error(start.str() + " puts the robot (partly) off the floor");
  }

  void AddObject(int index) {
    const scenes::Object& object = scene.objects[index];
    Body body;
    body.object = index;
    const Eigen::Isometry3d X_WO = object.pose.ToIsometry();
    if (object.physics == scenes::Physics::kNone || !object.mesh) {
      bodies.push_back(std::move(body));
      return;
    }
    const scenes::Mesh& mesh = *object.mesh;
    if (mesh.positions.empty() || mesh.indices.size() < 3) {
      throw Error(scene.source_path + ": object '" + object.name + "' has an empty mesh");
    }
    std::vector<Eigen::Vector3d> p_W;
    p_W.reserve(mesh.positions.size());
    double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
    for (const Eigen::Vector3f& p : mesh.positions) {
      p_W.push_back(X_WO * p.cast<double>());
      z_min = std::min(z_min, p_W.back().z());
      z_max = std::max(z_max, p_W.back().z());
    }
    // the floor is our own plane; a structure lying at floor level is that floor
    if (object.role == scenes::Role::kStructure && z_max <= internal::kFloorLevel) {
      floor_footprints.push_back(internal::ConvexHull(p_W));
      bodies.push_back(std::move(body));
      return;
    }
    body.collider = true;
    if (z_min <= robot_top + 0.05 && z_max >= -0.05) body.footprint = internal::ConvexHull(p_W);

    if (object.physics == scenes::Physics::kHazard) {
      // a trigger volume: the footprint extruded from below the floor to above the wheels
      auto hull = std::make_unique<btConvexHullShape>();
      const double top = std::max(z_max, 0.0) + 0.03;
      for (const Eigen::Vector3d& p : p_W) {
        hull->addPoint(btVector3(p.x(), p.y(), -0.02), false);
        hull->addPoint(btVector3(p.x(), p.y(), top), false);
      }
      hull->recalcLocalAabb();
      auto ghost = std::make_unique<btGhostObject>();
      ghost->setCollisionShape(hull.get());
      ghost->setWorldTransform(btTransform::getIdentity());
      ghost->setCollisionFlags(ghost->getCollisionFlags() |
                               btCollisionObject::CF_NO_CONTACT_RESPONSE |
                               btCollisionObject::CF_STATIC_OBJECT);
      ghost->setUserIndex(index);
      world.addCollisionObject(ghost.get(), kGroupEnv, kGroupRobot);
      body.hazard = true;
      body.bt = ghost.get();
      shapes.push_back(std::move(hull));
      objects.push_back(std::move(ghost));
    } else if (object.physics == scenes::Physics::kDynamic) {
      if (!(object.mass_kg > 0) || !std::isfinite(object.mass_kg)) {
        std::ostringstream out;
        out << scene.source_path << ": object '" << object.name << "' is dynamic but mass_kg = "
            << object.mass_kg << " (must be > 0)";
        throw Error(out.str());
      }
      // the body frame sits at the vertex centroid so the hull's inertia is about its middle
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3f& p : mesh.positions) centroid += p.cast<double>();
      centroid /= static_cast<double>(mesh.positions.size());
      body.X_OB.translation() = centroid;
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Eigen::Vector3f& p : mesh.positions) {
        body.p_O.push_back(p.cast<double>());
        hull->addPoint(ToBt(Eigen::Vector3d(p.cast<double>() - centroid)), false);
      }
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      body.dynamic = true;
      btRigidBody* rb = AddRigidBody(std::move(hull), object.mass_kg, ToBt(X_WO * body.X_OB),
                                     options.obstacle_friction, kGroupEnv,
                                     kGroupRobot | kGroupEnv, index);
      body.bt = rb;
    } else {
      auto tri = std::make_unique<btTriangleMesh>();
      for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        tri->addTriangle(ToBt(Eigen::Vector3d(mesh.positions[mesh.indices[t]].cast<double>())),
                         ToBt(Eigen::Vector3d(mesh.positions[mesh.indices[t + 1]].cast<double>())),
                         ToBt(Eigen::Vector3d(mesh.positions[mesh.indices[t + 2]].cast<double>())));
      }
      auto shape = std::make_unique<btBvhTriangleMeshShape>(tri.get(), true);
      meshes.push_back(std::move(tri));
      body.bt = AddRigidBody(std::move(shape), 0.0, ToBt(X_WO), options.obstacle_friction,
                             kGroupEnv, kGroupRobot | kGroupEnv, index);
    }
    bodies.push_back(std::move(body));
  }

  Eigen::Isometry3d ObjectPose(const Body& body) const {
    if (!body.dynamic) return scene.objects[body.object].pose.ToIsometry();
    return FromBt(body.bt->getWorldTransform()) * body.X_OB.inverse();
  }

  Eigen::Isometry3d RobotPose() const {
    return FromBt(chassis->getWorldTransform()) * X_RB.inverse();
  }

  void SetCommand(double v, double omega) {
    const scenes::RobotSpec& spec = scene.robot;
    if (!std::isfinite(v) || !std::isfinite(omega)) {
      std::ostringstream out;
      out << "command (v = " << v << ", omega = " << omega << ") is not finite";
      throw Error(out.str(), Error::Kind::kInternal);
    }
    double left = (v - omega * spec.track_width / 2) / spec.wheel_radius;
    double right = (v + omega * spec.track_width / 2) / spec.wheel_radius;
    const double peak = std::max(std::abs(left), std::abs(right));
    if (peak > spec.max_wheel_speed) {
      left *= spec.max_wheel_speed / peak;
      right *= spec.max_wheel_speed / peak;
    }
    target_speed[0] = left;
    target_speed[1] = right;
  }

  // moves each motor's speed towards its target by at most max_wheel_accel * dt
  void RampMotors() {
    const double max_change = options.max_wheel_accel * dt;
    for (int side = 0; side < 2; ++side) {
      motor_speed[side] +=
          std::clamp(target_speed[side] - motor_speed[side], -max_change, max_change);
      // the hinge motor drives body A relative to B; the wheel is B, so the sign flips
      hinge[side]->enableAngularMotor(true, -motor_speed[side], max_wheel_impulse);
    }
  }

  // rotation rate of a wheel about its axle relative to the chassis (+ = rolling forward)
  double WheelRate(int side) const {
    const btVector3 axle = chassis->getWorldTransform().getBasis().getColumn(1);
    return (wheel[side]->getAngularVelocity() - chassis->getAngularVelocity()).dot(axle);
  }

  void Step() {
    RampMotors();
    world.stepSimulation(dt, 0);
    ++steps;
    state.t = static_cast<double>(steps) * dt;  // no drift from summing dt
    UpdateOdometry();
    UpdateContacts();
    UpdateState();
  }

  void UpdateOdometry() {
    const scenes::RobotSpec& spec = scene.robot;
    double d[2];
    for (int side = 0; side < 2; ++side) {
      d[side] = WheelRate(side) * dt;
      if (options.odometry_noise > 0) {
        std::normal_distribution<double> noise(0.0, options.odometry_noise);
        d[side] *= 1.0 + noise(rng);
      }
    }
    state.wheel_angle_left += d[0];
    state.wheel_angle_right += d[1];
    const double ds = spec.wheel_radius * (d[0] + d[1]) / 2;
    const double dyaw = spec.wheel_radius * (d[1] - d[0]) / spec.track_width;
    scenes::Pose2& o = state.odometry;
    // midpoint rule: the heading halfway through the step
    o.x += ds * std::cos(o.yaw + dyaw / 2);
    o.y += ds * std::sin(o.yaw + dyaw / 2);
    o.yaw = std::remainder(o.yaw + dyaw, 2.0 * std::numbers::pi);
  }

  void UpdateContacts() {
    std::vector<char> now(bodies.size(), 0);
    std::vector<double> impulse(bodies.size(), 0.0);
    std::vector<Eigen::Vector3d> point(bodies.size(), Eigen::Vector3d::Zero());
    const int manifolds = dispatcher.getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const int a = manifold->getBody0()->getUserIndex();
      const int b = manifold->getBody1()->getUserIndex();
      int object;
      bool robot_is_0;
      if (a == kUserRobot && b >= 0) {
        object = b;
        robot_is_0 = true;
      } else if (b == kUserRobot && a >= 0) {
        object = a;
        robot_is_0 = false;
      } else {
        continue;
      }
      for (int c = 0; c < manifold->getNumContacts(); ++c) {
        const btManifoldPoint& pt = manifold->getContactPoint(c);
        if (pt.getDistance() > 1e-3) continue;
        if (!now[object]) {
          point[object] = FromBt(robot_is_0 ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
        }
        now[object] = 1;
        impulse[object] += pt.getAppliedImpulse();
      }
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const bool hazard = bodies[i].hazard;
      const bool hit = now[i] && (hazard || impulse[i] >= options.min_impulse);
      if (!hit) {
        touching[i] = -1;
        continue;
      }
      if (touching[i] < 0) {
        CollisionEvent event;
        event.t = state.t;
        event.object = static_cast<int>(i);
        event.obstacle = scene.objects[i].name;
        event.point = point[i];
        event.impulse = hazard ? 0.0 : impulse[i];
        event.hazard = hazard;
        touching[i] = static_cast<int>(state.collisions.size());
        state.collisions.push_back(std::move(event));
      } else if (!hazard) {
        CollisionEvent& event = state.collisions[touching[i]];
        event.impulse = std::max(event.impulse, impulse[i]);
      }
    }
  }

  void UpdateState() {
    const Eigen::Isometry3d X_WR = RobotPose();
    if (!IsFinite(X_WR)) {
      ++state.anomalies.nan_state;
    } else {
      state.X_WR = X_WR;
      state.pose = {X_WR.translation().x(), X_WR.translation().y(), YawOf(X_WR)};
      const Eigen::Vector3d v_W = FromBt(chassis->getLinearVelocity());
      state.v = v_W.dot(X_WR.linear().col(0));
      state.omega = chassis->getAngularVelocity().z();
    }
    const double radius = options.world_radius_m;
    for (std::size_t i = 0; i < robot_parts.size(); ++i) {
      if (!robot_left_world[i] && robot_parts[i]->getWorldTransform().getOrigin().length() > radius) {
        robot_left_world[i] = true;
        ++state.anomalies.left_world;
      }
    }
    state.X_WO.resize(bodies.size());
    for (Body& body : bodies) {
      state.X_WO[body.object] = ObjectPose(body);
      if (body.dynamic && !body.left_world &&
          body.bt->getWorldTransform().getOrigin().length() > radius) {
        body.left_world = true;
        ++state.anomalies.left_world;
      }
    }
  }

  // The range sensor's rays from its mount on the true robot pose: each reads the nearest hit on
  // an opaque collider; glass, hazards, the floor and the robot itself do not answer.
  std::vector<double> RangeScan() const {
    const scenes::RangeSensorSpec& sensor = scene.robot.range_sensor;
    std::vector<double> ranges(sensor.rays, sensor.max_range_m);
    if (!sensor.enabled) return ranges;
    const Eigen::Vector3d from = state.X_WR * Eigen::Vector3d(sensor.mount_x, 0.0, sensor.mount_height);
    for (int ray = 0; ray < sensor.rays; ++ray) {
      const double bearing = sensor.Bearing(ray);
      const Eigen::Vector3d to =
          from + state.X_WR.linear() * Eigen::Vector3d(std::cos(bearing), std::sin(bearing), 0.0) *
                     sensor.max_range_m;
      btCollisionWorld::AllHitsRayResultCallback hits(ToBt(from), ToBt(to));
      hits.m_collisionFilterGroup = kGroupRobot;  // the environment answers, the robot does not
      hits.m_collisionFilterMask = kGroupEnv;
      world.rayTest(ToBt(from), ToBt(to), hits);
      for (int h = 0; h < hits.m_collisionObjects.size(); ++h) {
        const int index = hits.m_collisionObjects[h]->getUserIndex();
        if (index < 0 || index >= static_cast<int>(bodies.size())) continue;  // the floor
        const Body& body = bodies[index];
        if (body.hazard || !body.collider || scene.IsTransparent(scene.objects[index])) continue;
        ranges[ray] = std::min(ranges[ray], hits.m_hitFractions[h] * sensor.max_range_m);
      }
    }
    return ranges;
  }

  double Clearance(int object) const {
    GLASSBOT_CHECK_MSG(object >= 0 && object < static_cast<int>(bodies.size()),
                       "object " << object);
    const Body& body = bodies[object];
    if (!body.collider) return std::numeric_limits<double>::infinity();
    internal::Polygon footprint = body.footprint;
    if (body.dynamic) {
      std::vector<Eigen::Vector3d> p_W;
      const Eigen::Isometry3d X_WO = state.X_WO[object];
      for (const Eigen::Vector3d& p : body.p_O) p_W.push_back(X_WO * p);
      footprint = internal::ConvexHull(p_W);
    }
    if (footprint.empty()) return std::numeric_limits<double>::infinity();
    return internal::PolygonDistance(RobotFootprint(state.X_WR), footprint);
  }
};

World::World(const scenes::Scene& scene, WorldOptions options, std::uint64_t seed) {
  options.Validate();
  impl_ = std::make_unique<Impl>(scene, options, seed);
}

World::~World() = default;

void World::SetCommand(double v, double omega) { impl_->SetCommand(v, omega); }
void World::Step() { impl_->Step(); }
void World::Advance(double seconds) {
  const long steps = std::lround(seconds / impl_->dt);
  for (long i = 0; i < steps; ++i) impl_->Step();
}
const State& World::state() const { return impl_->state; }
double World::dt() const { return impl_->dt; }
double World::Clearance(int object) const { return impl_->Clearance(object); }
std::vector<double> World::RangeScan() const { return impl_->RangeScan(); }
std::vector<Eigen::Vector2d> World::RobotFootprint() const { return impl_->robot_footprint_R; }
bool World::IsCollider(int object) const {
  GLASSBOT_CHECK(object >= 0 && object < static_cast<int>(impl_->bodies.size()));
  return impl_->bodies[object].collider;
}

}  // namespace glassbot::sim
