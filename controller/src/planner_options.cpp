// The planner's options by name and their bounds.
#include "glassbot/controller/planner_options.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "glassbot/error.hpp"
#include "glassbot/named_fields.hpp"

namespace glassbot::controller {
namespace {

#define GLASSBOT_FIELD(name) \
  NamedField<PlannerOptions> { #name, &PlannerOptions::name }
constexpr std::array kPlannerFields{
    GLASSBOT_FIELD(glass_probability),  GLASSBOT_FIELD(camera_max_range_m),
    GLASSBOT_FIELD(free_margin_m),      GLASSBOT_FIELD(grid_resolution_m),
    GLASSBOT_FIELD(grid_size_m),        GLASSBOT_FIELD(grid_recenter_m),
    GLASSBOT_FIELD(log_odds_hit),       GLASSBOT_FIELD(log_odds_miss),
    GLASSBOT_FIELD(log_odds_max),       GLASSBOT_FIELD(log_odds_min),
    GLASSBOT_FIELD(occupied_log_odds),  GLASSBOT_FIELD(footprint_front_m),
    GLASSBOT_FIELD(footprint_rear_m),   GLASSBOT_FIELD(footprint_half_width_m),
    GLASSBOT_FIELD(footprint_circles),  GLASSBOT_FIELD(safety_margin_m),
    GLASSBOT_FIELD(max_speed),          GLASSBOT_FIELD(max_yaw_rate),
    GLASSBOT_FIELD(max_accel),          GLASSBOT_FIELD(max_yaw_accel),
    GLASSBOT_FIELD(control_period_s),   GLASSBOT_FIELD(speed_samples),
    GLASSBOT_FIELD(yaw_rate_samples),   GLASSBOT_FIELD(horizon_s),
    GLASSBOT_FIELD(rollout_dt_s),       GLASSBOT_FIELD(progress_weight),
    GLASSBOT_FIELD(heading_weight),     GLASSBOT_FIELD(clearance_weight),
    GLASSBOT_FIELD(clearance_soft_m),   GLASSBOT_FIELD(lookahead_m),
    GLASSBOT_FIELD(navfn_resolution_m), GLASSBOT_FIELD(navfn_margin_m),
    GLASSBOT_FIELD(inflation_m),        GLASSBOT_FIELD(obstacle_cost),
    GLASSBOT_FIELD(unknown_cost),       GLASSBOT_FIELD(tight_cost),
    GLASSBOT_FIELD(lethal_cost),        GLASSBOT_FIELD(opaque_lethal_cost),
    GLASSBOT_FIELD(replan_period_s),    GLASSBOT_FIELD(goal_tolerance_m),
    GLASSBOT_FIELD(stuck_time_s),       GLASSBOT_FIELD(stuck_distance_m),
    GLASSBOT_FIELD(blocked_frames),     GLASSBOT_FIELD(backoff_speed),
    GLASSBOT_FIELD(backoff_m),          GLASSBOT_FIELD(recovery_yaw_rate),
    GLASSBOT_FIELD(recovery_turn_rad),  GLASSBOT_FIELD(heading_tolerance),
};
#undef GLASSBOT_FIELD

// a finite value within [lo, hi] (a bound of NaN is no bound)
bool In(double value, double lo, double hi) {
  return std::isfinite(value) && value >= lo && value <= hi;
}
bool Positive(double value) { return std::isfinite(value) && value > 0; }
bool NonNegative(double value) { return std::isfinite(value) && value >= 0; }

}  // namespace

void PlannerOptions::Set(const std::string& name, const std::string& value) {
  SetNamedField(kPlannerFields, "planner", *this, name, value);
}

std::vector<std::string> PlannerOptions::FieldNames() { return NamedFieldNames(kPlannerFields); }

void PlannerOptions::Validate() const {
  const OptionCheck require{"planner"};
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  require(In(glass_probability, 0, 1), "glass_probability", "in [0, 1]", glass_probability);
  require(Positive(camera_max_range_m), "camera_max_range_m", "> 0", camera_max_range_m);
  require(NonNegative(free_margin_m), "free_margin_m", ">= 0", free_margin_m);
  require(In(grid_resolution_m, 0.01, 0.5), "grid_resolution_m", "in [0.01, 0.5]",
          grid_resolution_m);
  require(In(grid_size_m, 1, 50) && grid_size_m >= 8 * grid_resolution_m, "grid_size_m",
          "in [1, 50] and >= 8 cells", grid_size_m);
  require(In(grid_recenter_m, 0, grid_size_m / 4), "grid_recenter_m", "in [0, grid_size_m / 4]",
          grid_recenter_m);
  require(Positive(log_odds_hit), "log_odds_hit", "> 0", log_odds_hit);
  require(Positive(log_odds_miss), "log_odds_miss", "> 0", log_odds_miss);
  require(std::isfinite(log_odds_max) && log_odds_max >= log_odds_hit, "log_odds_max",
          ">= log_odds_hit", log_odds_max);
  require(std::isfinite(log_odds_min) && log_odds_min <= -log_odds_miss, "log_odds_min",
          "<= -log_odds_miss", log_odds_min);
  require(std::isfinite(occupied_log_odds) && occupied_log_odds > 0 &&
              occupied_log_odds <= log_odds_max,
          "occupied_log_odds", "in (0, log_odds_max]", occupied_log_odds);
  require(NonNegative(footprint_front_m), "footprint_front_m", ">= 0", footprint_front_m);
  require(NonNegative(footprint_rear_m), "footprint_rear_m", ">= 0", footprint_rear_m);
  require(Positive(footprint_half_width_m), "footprint_half_width_m", "> 0",
          footprint_half_width_m);
  require(footprint_circles >= 1 && footprint_circles <= 16, "footprint_circles", "in [1, 16]",
          footprint_circles);
  require(NonNegative(safety_margin_m), "safety_margin_m", ">= 0", safety_margin_m);
  require(Positive(max_speed), "max_speed", "> 0", max_speed);
  require(Positive(max_yaw_rate), "max_yaw_rate", "> 0", max_yaw_rate);
  require(Positive(max_accel), "max_accel", "> 0", max_accel);
  require(Positive(max_yaw_accel), "max_yaw_accel", "> 0", max_yaw_accel);
  require(Positive(control_period_s) && control_period_s <= 1, "control_period_s", "in (0, 1]",
          control_period_s);
  require(speed_samples >= 1 && speed_samples <= 50, "speed_samples", "in [1, 50]", speed_samples);
  require(yaw_rate_samples >= 1 && yaw_rate_samples <= 100, "yaw_rate_samples", "in [1, 100]",
          yaw_rate_samples);
  require(Positive(horizon_s) && horizon_s <= 10, "horizon_s", "in (0, 10]", horizon_s);
  require(Positive(rollout_dt_s) && rollout_dt_s <= horizon_s, "rollout_dt_s", "in (0, horizon_s]",
          rollout_dt_s);
  require(NonNegative(progress_weight), "progress_weight", ">= 0", progress_weight);
  require(NonNegative(heading_weight), "heading_weight", ">= 0", heading_weight);
  require(NonNegative(clearance_weight), "clearance_weight", ">= 0", clearance_weight);
  require(Positive(clearance_soft_m), "clearance_soft_m", "> 0", clearance_soft_m);
  require(Positive(lookahead_m), "lookahead_m", "> 0", lookahead_m);
  require(std::isfinite(navfn_resolution_m) && navfn_resolution_m >= grid_resolution_m &&
              navfn_resolution_m <= grid_size_m / 4,
          "navfn_resolution_m", "in [grid_resolution_m, grid_size_m / 4]", navfn_resolution_m);
  require(NonNegative(navfn_margin_m), "navfn_margin_m", ">= 0", navfn_margin_m);
  require(NonNegative(inflation_m), "inflation_m", ">= 0", inflation_m);
  require(NonNegative(obstacle_cost), "obstacle_cost", ">= 0", obstacle_cost);
  require(std::isfinite(unknown_cost) && unknown_cost >= 1, "unknown_cost", ">= 1", unknown_cost);
  require(std::isfinite(lethal_cost) && lethal_cost >= 1, "lethal_cost", ">= 1", lethal_cost);
  require(std::isfinite(opaque_lethal_cost) && opaque_lethal_cost >= lethal_cost,
          "opaque_lethal_cost", ">= lethal_cost", opaque_lethal_cost);
  require(std::isfinite(tight_cost) && tight_cost >= 1 && tight_cost <= lethal_cost, "tight_cost",
          "in [1, lethal_cost]", tight_cost);
  require(In(replan_period_s, 0, 10), "replan_period_s", "in [0, 10]", replan_period_s);
  require(NonNegative(goal_tolerance_m), "goal_tolerance_m", ">= 0", goal_tolerance_m);
  require(Positive(stuck_time_s), "stuck_time_s", "> 0", stuck_time_s);
  require(NonNegative(stuck_distance_m), "stuck_distance_m", ">= 0", stuck_distance_m);
  require(blocked_frames >= 1, "blocked_frames", ">= 1", blocked_frames);
  require(Positive(backoff_speed), "backoff_speed", "> 0", backoff_speed);
  require(NonNegative(backoff_m), "backoff_m", ">= 0", backoff_m);
  require(Positive(recovery_yaw_rate) && recovery_yaw_rate <= max_yaw_rate, "recovery_yaw_rate",
          "in (0, max_yaw_rate]", recovery_yaw_rate);
  require(Positive(recovery_turn_rad) && recovery_turn_rad <= kTwoPi, "recovery_turn_rad",
          "in (0, 2 pi]", recovery_turn_rad);
  require(Positive(heading_tolerance), "heading_tolerance", "> 0", heading_tolerance);
}

}  // namespace glassbot::controller
