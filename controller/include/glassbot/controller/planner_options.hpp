// The local planner's options: how glass and laser hits become a floor grid, the robot's
// footprint and limits, the dynamic window's sampling and scores, and the recovery behaviour.
// One flat struct, so `--controller-option NAME=VALUE` and sweep files reach every field.
#pragma once

#include <numbers>
#include <string>
#include <vector>

namespace glassbot::controller {

struct PlannerOptions {
  // --- camera: glass on the floor plane
  double glass_probability = 0.5;   // [0, 1]: a pixel of the probability map at or above is glass
  double camera_max_range_m = 3.5;  // m, > 0: floor seen farther from the camera is not used (at
                                    // 3 m one pixel row spans ~0.1 m of floor; more = earlier
                                    // but coarser obstacles)
  double free_margin_m = 0.1;       // m, >= 0: a view clears the floor only up to this short of
                                    // the glass foot it sees (its projection is uncertain by ~1
                                    // cell)

  // --- the occupancy grid: a square window in the odometry frame that rolls with the robot
  double grid_resolution_m = 0.05;  // m, [0.01, 0.5]: cell side (finer = narrower gaps resolved,
                                    // more cells to update)
  double grid_size_m = 8.0;         // m, [1, 50], >= 8 cells: side of the window; what leaves it
                                    // is forgotten (8 m keeps >= 3 m behind the robot)
  double grid_recenter_m = 1.0;     // m, [0, grid_size_m / 4]: the window rolls (by whole cells)
                                    // once the robot is this far from its centre along x or y
  double log_odds_hit = 0.85;       // > 0: evidence a frame adds to a cell seen occupied (p = 0.7)
  double log_odds_miss = 0.4;       // > 0: evidence a frame takes from a cell seen free (p = 0.4)
  double log_odds_max = 3.5;        // >= log_odds_hit: bound; more = more free views to clear a
                                    // long-seen obstacle (with the defaults 8 frames)
  double log_odds_min = -2.0;       // <= -log_odds_miss: bound on the free side (how fast a cleared
                                    // cell can be marked again)
  double occupied_log_odds = 0.5;   // (0, log_odds_max]: a cell at or above is an obstacle (with
                                    // the defaults one hit; raise it for noisy detectors)

  // --- the robot: a rectangle in the robot frame (x forward, origin between the wheels). The
  // defaults are the shipped robot: chassis 0.36 m long with 15 % of it behind the axle, wheels of
  // radius 0.05 m on a 0.30 m track (0.40 m across); the simulator sets them from the scene.
  double footprint_front_m = 0.126;      // m, >= 0: origin to the front edge
  double footprint_rear_m = 0.234;       // m, >= 0: origin to the rear edge
  double footprint_half_width_m = 0.20;  // m, > 0: half the width across the wheels
  int footprint_circles = 3;             // [1, 16]: circles along the length that cover the
                                         // rectangle (more = closer to it, more look-ups per pose)
  double safety_margin_m = 0.03;         // m, >= 0: clearance every planned pose keeps

  // --- limits (the shipped robot's max_speed is 0.5 m/s; its wheels reach 2 m/s^2)
  double max_speed = 0.5;         // m/s, > 0: forward speed limit
  double max_yaw_rate = 1.5;      // rad/s, > 0
  double max_accel = 1.0;         // m/s^2, > 0: the dynamic window's speed change per second
  double max_yaw_accel = 3.0;     // rad/s^2, > 0
  double control_period_s = 0.1;  // s, (0, 1]: the window's time step on the first frame (later,
                                  // the time between observations, capped at this times 3)

  // --- the dynamic window approach (Fox, Burgard, Thrun 1997): arcs of constant (v, omega)
  int speed_samples = 6;          // [1, 50]: speeds sampled across the window
  int yaw_rate_samples = 15;      // [1, 100]: yaw rates sampled across the window
  double horizon_s = 1.5;         // s, (0, 10]: how far each arc is simulated and checked
  double rollout_dt_s = 0.1;      // s, (0, horizon_s]: pose spacing along an arc
  double progress_weight = 1.0;   // >= 0: cost per metre of navigation function at the arc's end
  double heading_weight = 0.3;    // >= 0: cost per radian between the arc's end heading and the
                                  // direction to the path's look-ahead point
  double clearance_weight = 0.5;  // >= 0: cost of an arc that touches the safety margin, falling
                                  // linearly to 0 at clearance_soft_m
  double clearance_soft_m = 0.3;  // m, > 0: clearance beyond which an arc pays nothing for it
  double lookahead_m = 1.0;       // m, > 0: how far along the path the heading score looks

  // --- the navigation function: fast marching from the goal over a coarser copy of the grid (or
  // from the window's border, at the straight-line distance to a goal outside it)
  double navfn_resolution_m = 0.1;  // m, >= grid_resolution_m: its cell (rounded to a whole
                                    // number of grid cells; coarser = faster, gaps less exact)
  double navfn_margin_m = 0.05;     // m, >= 0: clearance it asks beyond the arcs' (footprint and
                                    // safety margin): a gap the arcs would barely pass costs
                                    // tight_cost, so the path takes a wider way where there is one
  double inflation_m = 0.4;         // m, >= 0: distance beyond the footprint over which cells near
                                    // obstacles cost extra (keeps paths in the middle of gaps)
  double obstacle_cost = 3.0;       // >= 0: extra cost per metre at the footprint's edge, falling
                                    // linearly to 0 at inflation_m
  double unknown_cost = 2.0;        // >= 1: cost per metre in the open where no sensor has seen
                                    // the floor (1 = unknown is free): a way through floor seen
                                    // free is taken before one through walls not yet seen
  double tight_cost = 20.0;         // [1, lethal_cost]: cost per metre where the footprint fits
                                    // with the arcs' margin but not navfn_margin_m beyond it (a
                                    // narrow gap is still a way: cheaper than a wall)
  double lethal_cost = 50.0;        // >= 1: cost per metre where the footprint does not fit even
                                    // with the arcs' margin (finite, so every cell has a value;
                                    // detours are cheaper)
  double opaque_lethal_cost = 50.0;  // >= lethal_cost: the same where what the footprint would
                                     // overlap is the laser's (walls, boards). Dearer makes a way
                                     // that only the camera's glass closes be tried before one
                                     // through a wall (a laser hit is seldom false, a glass cell
                                     // often is); the default prices both alike, since on the
                                     // validation sweeps 500 traded timeouts for collisions
                                     // with panes the net sees late (results/sweeps.md)
  double replan_period_s = 0.5;     // s, [0, 10]: how often it is computed afresh (0 = every
                                    // frame); sooner when the window rolls, the goal moves or an
                                    // obstacle appears on the path (arcs see every frame's grid)

  // --- the goal and recovery (back off, rotate, re-plan)
  double goal_tolerance_m = 0.1;   // m, >= 0: nearer than this the planner stops
  double stuck_time_s = 4.0;       // s, > 0: moving less than stuck_distance_m for this long ...
  double stuck_distance_m = 0.1;   // m, >= 0: ... starts a recovery
  int blocked_frames = 3;          // >= 1: frames in a row without a safe arc that start one
  double backoff_speed = 0.15;     // m/s, > 0: reverse speed of the back-off
  double backoff_m = 0.2;          // m, >= 0: least distance backed off, and on while the robot
                                   // cannot turn there (0 = none; the way back is the way it came)
  double recovery_yaw_rate = 1.0;  // rad/s, (0, max_yaw_rate]: rotation speed of the recovery
  double recovery_turn_rad = std::numbers::pi / 2;  // rad, (0, 2 pi]: rotation when the path
                                                    // already lies ahead (else: to face it)
  double heading_tolerance = 0.2;  // rad, > 0: the rotation ends this near its target heading

  void Validate() const;  // throws Error naming the field and the bound it breaks

  // Sets the field called `name` (as spelled above) from `value`; throws Error naming both when
  // the name is unknown or the value not a number of the field's type. Not validated.
  void Set(const std::string& name, const std::string& value);
  static std::vector<std::string> FieldNames();  // the names Set accepts, in declaration order
};

}  // namespace glassbot::controller
