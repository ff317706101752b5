// The local planner's frame: evidence into the grid, the distance field and navigation function,
// then the dynamic window's arcs (or the recovery's back-off and rotation) and the command.
#include "glassbot/controller/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "angles.hpp"
#include "costmap.hpp"
#include "glassbot/controller/floor_evidence.hpp"
#include "glassbot/enum_names.hpp"
#include "glassbot/error.hpp"

namespace glassbot::controller {
namespace {

constexpr EnumNames<PlannerMode, 4> kModes{{
    {PlannerMode::kPlan, "plan"},
    {PlannerMode::kBackOff, "back_off"},
    {PlannerMode::kRotate, "rotate"},
    {PlannerMode::kGoal, "goal"},
}};

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// clearance reported beyond the window, where nothing is known (m): free
constexpr double kOutsideClearance = 1e3;

using internal::WrapAngle;

// The point `length` along the polyline (its last point if it is shorter).
Eigen::Vector2d PointAlong(const std::vector<Eigen::Vector2d>& path, double length) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double step = (path[k] - path[k - 1]).norm();
    if (step >= length && step > 0) return path[k - 1] + (path[k] - path[k - 1]) * (length / step);
    length -= step;
  }
  return path.back();
}

// n samples spread evenly over [lo, hi] (the top of it for n = 1)
double Sample(double lo, double hi, int k, int n) {
  return n == 1 ? hi : lo + (hi - lo) * k / (n - 1);
}

}  // namespace

std::string ToString(PlannerMode mode) { return EnumName(kModes, mode); }
PlannerMode PlannerModeFromString(const std::string& text) {
  return EnumFromName(kModes, text, "planner mode");
}

struct Planner::Impl {
  explicit Impl(const PlannerOptions& o) : options(o), grid(o) {
    // circles along the footprint's length that cover it: radius from the half-spacing and the
    // half width
    const double length = o.footprint_front_m + o.footprint_rear_m;
    const double spacing = length / o.footprint_circles;
    for (int k = 0; k < o.footprint_circles; ++k)
      circles_x.push_back(-o.footprint_rear_m + spacing * (k + 0.5));
    radius = std::hypot(spacing / 2, o.footprint_half_width_m);
  }

  double Clearance(double x, double y, double yaw) const {
    return Clearance(x, y, std::cos(yaw), std::sin(yaw));
  }
  double Clearance(double x, double y, double c, double s) const {
    double clearance = std::numeric_limits<double>::infinity();
    for (double cx : circles_x) {
      // an occupied cell's obstacle may lie anywhere in it: half a cell nearer than its centre
      const double d = distance.At({x + c * cx, y + s * cx}, kOutsideClearance);
      clearance = std::min(clearance, d - grid.resolution() / 2 - radius);
    }
    return clearance;
  }

  // Simulates the arc (v, omega) from `start` for `duration` into `poses` (start excluded);
  // returns its smallest clearance.
  double Rollout(const Pose& start, double v, double omega, double duration,
                 std::vector<Pose>& poses) const {
    poses.clear();
    const int steps =
        std::max(1, static_cast<int>(std::ceil(duration / options.rollout_dt_s - 1e-9)));
    double clearance = std::numeric_limits<double>::infinity();
    const double c0 = std::cos(start.yaw), s0 = std::sin(start.yaw);
    for (int k = 1; k <= steps; ++k) {
      const double t = std::min(k * options.rollout_dt_s, duration);
      Pose pose;
      pose.yaw = start.yaw + omega * t;
      const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
      if (std::abs(omega) < 1e-9) {
        pose.x = start.x + v * t * c0;
        pose.y = start.y + v * t * s0;
      } else {
        pose.x = start.x + v / omega * (s - s0);
        pose.y = start.y - v / omega * (c - c0);
      }
      poses.push_back(pose);
      clearance = std::min(clearance, Clearance(pose.x, pose.y, c, s));
    }
    return clearance;
  }

  // the least clearance an arc may keep: the margin, or, where the robot already stands nearer
  // (an obstacle seen late, a tight spot), no nearer than now (give or take a millimetre of
  // interpolation)
  double Floor(const Pose& now) const {
    return std::min(options.safety_margin_m, Clearance(now.x, now.y, now.yaw)) - 1e-3;
  }

  void StartRecovery(const Observation& obs) {
    ++recoveries;
    arc.clear();
    backoff_start = anchor = {obs.odometry.x, obs.odometry.y};
    anchor_t = obs.t;
    if (options.backoff_m > 0) {
      mode = PlannerMode::kBackOff;
    } else {
      EnterRotate(obs);
    }
  }

  void EnterRotate(const Observation& obs) {
    mode = PlannerMode::kRotate;
    rotate_start_t = obs.t;
    rotate_reversed = false;
    rotate_last_yaw = obs.odometry.yaw;
    const Eigen::Vector2d p(obs.odometry.x, obs.odometry.y);
    const Eigen::Vector2d to_path = lookahead - p;
    const double error = WrapAngle(std::atan2(to_path.y(), to_path.x()) - obs.odometry.yaw);
    if (to_path.norm() > grid.resolution() && std::abs(error) > options.heading_tolerance) {
      rotate_remaining = error;  // face the path
      return;
    }
    // the path lies ahead but cannot be followed: turn to look at the side with more room
    const Eigen::Vector2d left(-std::sin(obs.odometry.yaw), std::cos(obs.odometry.yaw));
    const double reach = 2 * radius + options.safety_margin_m;
    const bool turn_left = distance.At(p + reach * left, kOutsideClearance) >=
                           distance.At(p - reach * left, kOutsideClearance);
    rotate_remaining = turn_left ? options.recovery_turn_rad : -options.recovery_turn_rad;
  }

  void EndRecovery(const Observation& obs) {
    mode = PlannerMode::kPlan;
    anchor = {obs.odometry.x, obs.odometry.y};
    anchor_t = obs.t;
    blocked = 0;
  }

  // kPlan: the dynamic window's best safe arc
  Command PlanStep(const Observation& obs, double dt) {
    const PlannerOptions& o = options;
    const Pose& now = obs.odometry;
    const double v_lo = std::clamp(last.v - o.max_accel * dt, 0.0, o.max_speed);
    const double v_hi = std::clamp(last.v + o.max_accel * dt, 0.0, o.max_speed);
    const double w_lo =
        std::clamp(last.omega - o.max_yaw_accel * dt, -o.max_yaw_rate, o.max_yaw_rate);
    const double w_hi =
        std::clamp(last.omega + o.max_yaw_accel * dt, -o.max_yaw_rate, o.max_yaw_rate);
    const double floor = Floor(now);

    Command best_command;
    double best_cost = std::numeric_limits<double>::infinity();
    auto consider = [&](double v, double w) {
      // standing still is no plan, nor is an arc that within the horizon neither moves the robot
      // by half a grid cell nor turns it by heading_tolerance (the sampled yaw rates straddle 0
      // by a rounding error): chosen as the best, it would hold the robot until stuck_time_s
      // where no arc is safe and useful, instead of starting the recovery now
      if (v * o.horizon_s < grid.resolution() / 2 &&
          std::abs(w) * o.horizon_s < o.heading_tolerance)
        return;
      const double clearance = Rollout(now, v, w, o.horizon_s, candidate);
      if (clearance < floor) return;
      const double cost = Cost(candidate.back(), clearance, /*reverse=*/false);
      if (cost < best_cost) {
        best_cost = cost;
        best_command = {v, w};
        arc.swap(candidate);
      }
    };
    for (int a = 0; a < o.speed_samples; ++a) {
      const double v = Sample(v_lo, v_hi, a, o.speed_samples);
      for (int b = 0; b < o.yaw_rate_samples; ++b)
        consider(v, Sample(w_lo, w_hi, b, o.yaw_rate_samples));
      // straight ahead is worth a sample wherever the window holds it
      if (w_lo < 0 && w_hi > 0) consider(v, 0.0);
    }

    if (!std::isfinite(best_cost)) {
      // no safe arc: stop (the wheels brake harder than the window's limits) and count
      arc.clear();
      if (++blocked >= o.blocked_frames) StartRecovery(obs);
      return {};
    }
    blocked = 0;
    // progress watch: moving less than stuck_distance_m for stuck_time_s is being stuck
    const Eigen::Vector2d p(now.x, now.y);
    if ((p - anchor).norm() > o.stuck_distance_m) {
      anchor = p;
      anchor_t = obs.t;
    } else if (obs.t - anchor_t >= o.stuck_time_s) {
      StartRecovery(obs);
      return {};
    }
    return best_command;
  }

  // whether rotating in place by a quarter turn, either way, keeps the margin
  bool CanRotate(const Pose& now) {
    const double floor = Floor(now);
    const double quarter = std::numbers::pi / 2 / options.recovery_yaw_rate;
    for (double sign : {1.0, -1.0})
      if (Rollout(now, 0.0, sign * options.recovery_yaw_rate, quarter, candidate) >= floor)
        return true;
    return false;
  }

  // The cost of an arc ending at `end` with least clearance `clearance`: the navigation
  // function there, the angle between the way the robot then drives and the look-ahead point
  // (its back for a reverse arc), and crowding.
  double Cost(const Pose& end, double clearance, bool reverse) const {
    const PlannerOptions& o = options;
    const Eigen::Vector2d p_end(end.x, end.y);
    const Eigen::Vector2d to_look = lookahead - p_end;
    const double facing = reverse ? end.yaw + std::numbers::pi : end.yaw;
    const double heading = to_look.norm() > grid.resolution()
                               ? std::abs(WrapAngle(std::atan2(to_look.y(), to_look.x()) - facing))
                               : 0.0;
    const double crowding = std::max(0.0, 1.0 - clearance / o.clearance_soft_m);
    return o.progress_weight * navfn.At(p_end) + o.heading_weight * heading +
           o.clearance_weight * crowding;
  }

  // kBackOff: reverse for backoff_m, and on while the robot cannot turn there (out of a dead
  // end narrower than its turning circle), on the best safe reverse arc (by Cost, its back
  // toward the path), checked until the frame after next
  Command BackOffStep(const Observation& obs) {
    const PlannerOptions& o = options;
    const Pose& now = obs.odometry;
    const Eigen::Vector2d p(now.x, now.y);
    const double travelled = (p - backoff_start).norm();
    // a robot held by what it touches makes no way back: then it turns as it can
    if ((p - anchor).norm() > o.stuck_distance_m) {
      anchor = p;
      anchor_t = obs.t;
    }
    const bool held = obs.t - anchor_t >= o.stuck_time_s;
    if ((travelled >= o.backoff_m && CanRotate(now)) || held) {
      EnterRotate(obs);
      return {};
    }
    const double duration = 2.0 * o.control_period_s;
    const double floor = Floor(now);
    Command best_command;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int b = 0; b <= o.yaw_rate_samples; ++b) {
      // straight back first, then arcs across the recovery's yaw rates
      const double w =
          b == 0 ? 0.0
                 : Sample(-o.recovery_yaw_rate, o.recovery_yaw_rate, b - 1, o.yaw_rate_samples);
      const double clearance = Rollout(now, -o.backoff_speed, w, duration, candidate);
      if (clearance < floor) continue;
      const double cost = Cost(candidate.back(), clearance, /*reverse=*/true);
      if (cost < best_cost) {
        best_cost = cost;
        best_command = {-o.backoff_speed, w};
        arc.swap(candidate);
      }
    }
    if (!std::isfinite(best_cost)) {
      EnterRotate(obs);
      return {};
    }
    return best_command;
  }

  // kRotate: rotate in place by rotate_remaining while that is safe (the other way round if
  // that way is blocked)
  Command RotateStep(const Observation& obs) {
    const PlannerOptions& o = options;
    const Pose& now = obs.odometry;
    rotate_remaining -= WrapAngle(now.yaw - rotate_last_yaw);
    rotate_last_yaw = now.yaw;
    const bool late = obs.t - rotate_start_t > kTwoPi / o.recovery_yaw_rate + 1.0;
    if (std::abs(rotate_remaining) < o.heading_tolerance || late) {
      EndRecovery(obs);
      return {};
    }
    const double floor = Floor(now);
    while (true) {
      const double w = std::copysign(o.recovery_yaw_rate, rotate_remaining);
      const double duration =
          std::min(2.0 * o.control_period_s, std::abs(rotate_remaining) / o.recovery_yaw_rate);
      if (Rollout(now, 0.0, w, duration, candidate) >= floor) {
        arc.swap(candidate);
        return {0.0, w};
      }
      if (rotate_reversed) break;
      // the same heading the other way round, once (back and forth would never end)
      rotate_reversed = true;
      rotate_remaining -= std::copysign(kTwoPi, rotate_remaining);
    }
    EndRecovery(obs);  // boxed in: nothing to do but re-plan
    return {};
  }

  PlannerOptions options;
  OccupancyGrid grid;
  internal::DistanceField distance;  // to every obstacle, each frame (the arcs' clearance)
  internal::DistanceField opaque;    // to the laser's, at each replan (the navigation function's)
  internal::NavigationFunction navfn;
  FloorEvidence evidence;
  std::vector<double> circles_x;  // footprint circle centres along the robot's x axis (m)
  double radius = 0.0;            // their radius (m)

  // state
  bool started = false;
  double last_t = 0.0;
  Command last;  // the last command: the dynamic window's centre
  PlannerMode mode = PlannerMode::kPlan;
  int blocked = 0;                                   // frames in a row without a safe arc
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  // progress watch: where and when the
  double anchor_t = 0.0;                             // robot last moved stuck_distance_m
  int recoveries = 0;
  Eigen::Vector2d backoff_start = Eigen::Vector2d::Zero();
  double rotate_remaining = 0.0;  // rad, signed
  bool rotate_reversed = false;   // turned round to the other way once already
  double rotate_last_yaw = 0.0;
  double rotate_start_t = 0.0;
  double navfn_t = 0.0;  // when the navigation function was last computed
  std::vector<Pose> arc, candidate;
  std::vector<Eigen::Vector2d> path;
  Eigen::Vector2d lookahead = Eigen::Vector2d::Zero();
};

Planner::Planner(PlannerOptions options) {
  options.Validate();
  impl_ = std::make_unique<Impl>(options);
}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

void Planner::Reset() { impl_ = std::make_unique<Impl>(impl_->options); }

Command Planner::Step(const Observation& obs) {
  Impl& s = *impl_;
  const PlannerOptions& o = s.options;
  double dt = o.control_period_s;
  if (s.started && obs.t > s.last_t) dt = std::min(obs.t - s.last_t, 3.0 * o.control_period_s);
  const Eigen::Vector2d p(obs.odometry.x, obs.odometry.y);
  if (!s.started) {
    s.started = true;
    s.anchor = p;
    s.anchor_t = obs.t;
  }

  // evidence into the grid: the laser first, so that the camera's view of the same frame wins
  // where both touch a cell of its own layer (they never share one)
  s.grid.Follow(p);
  if (obs.scan) {
    obs.laser.Validate();
    s.evidence.clear();
    AddLaserEvidence(*obs.scan, obs.laser, s.evidence);
    s.grid.Integrate(Layer::kLaser, s.evidence, obs.odometry);
  }
  if (obs.detection) {
    obs.camera.Validate();
    s.evidence.clear();
    AddCameraEvidence(detector::LowestGlass(*obs.detection, o.glass_probability), obs.camera, o,
                      s.evidence);
    s.grid.Integrate(Layer::kGlass, s.evidence, obs.odometry);
  }

  // the costmap and the path toward the goal: the navigation function afresh every
  // replan_period_s, or sooner when it no longer fits the window or the goal, or when the path
  // it gives now crosses cells that have narrowed (tight or lethal where they were not)
  s.distance.Compute(s.grid);
  const double reach = s.radius + o.safety_margin_m;
  bool replan = !s.navfn.ComputedFor(s.grid, obs.goal) || obs.t - s.navfn_t >= o.replan_period_s;
  if (!replan) {
    s.path = s.navfn.PathFrom(p);
    for (const Eigen::Vector2d& q : s.path)
      replan |= s.navfn.Narrowed(s.navfn.CostAt(q),
                                 s.distance.At(q, kOutsideClearance) - s.grid.resolution() / 2);
  }
  if (replan) {
    // the laser's own distance field only where it changes a price (with both lethal costs
    // alike, every obstacle's field gives the same costs)
    const bool opaque_dearer = o.opaque_lethal_cost > o.lethal_cost;
    if (opaque_dearer) s.opaque.Compute(s.grid, LayerBit(Layer::kLaser));
    s.navfn.Compute(s.grid, s.distance, opaque_dearer ? s.opaque : s.distance, obs.goal, reach, o);
    s.navfn_t = obs.t;
    s.path = s.navfn.PathFrom(p);
  }
  s.lookahead = s.path.size() >= 2 ? PointAlong(s.path, o.lookahead_m) : obs.goal;
  if (s.path.size() >= 2 && (obs.goal - p).norm() <= o.lookahead_m) s.lookahead = obs.goal;

  Command command;
  if ((obs.goal - p).norm() <= o.goal_tolerance_m) {
    s.mode = PlannerMode::kGoal;
    s.arc.clear();
  } else {
    if (s.mode == PlannerMode::kGoal) s.EndRecovery(obs);
    // a mode may hand over to the next within the frame (plan -> back off -> rotate -> plan)
    for (int pass = 0; pass < 4; ++pass) {
      const PlannerMode before = s.mode;
      switch (s.mode) {
        case PlannerMode::kPlan:
          command = s.PlanStep(obs, dt);
          break;
        case PlannerMode::kBackOff:
          command = s.BackOffStep(obs);
          break;
        case PlannerMode::kRotate:
          command = s.RotateStep(obs);
          break;
        case PlannerMode::kGoal:
          break;
      }
      if (s.mode == before) break;
    }
  }
  s.last = command;
  s.last_t = obs.t;
  return command;
}

const std::string& Planner::name() const {
  static const std::string kName = "planner";
  return kName;
}
const PlannerOptions& Planner::options() const { return impl_->options; }
const OccupancyGrid& Planner::grid() const { return impl_->grid; }
PlannerMode Planner::mode() const { return impl_->mode; }
const std::vector<Pose>& Planner::arc() const { return impl_->arc; }
const std::vector<Eigen::Vector2d>& Planner::path() const { return impl_->path; }
int Planner::recoveries() const { return impl_->recoveries; }
double Planner::Clearance(const Pose& pose) const {
  return impl_->Clearance(pose.x, pose.y, pose.yaw);
}

}  // namespace glassbot::controller
