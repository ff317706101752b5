// The controller interface: an Observation of one camera frame in, a Command out. Two
// controllers stand behind it, chosen by name: `turn` (Algorithm 1 of the paper, turn.hpp) and
// `planner` (the local planner on a floor grid from camera and laser, planner.hpp). Either takes
// any detector's Detection; neither sees the simulator.
#pragma once

#include <memory>
#include <string>

#include "glassbot/controller/observation.hpp"

namespace glassbot::controller {

struct TurnOptions;
struct PlannerOptions;

class Controller {
 public:
  virtual ~Controller() = default;

  // One frame: the command to hold until the next. Throws Error for an observation whose camera
  // or laser geometry is invalid.
  virtual Command Step(const Observation& observation) = 0;
  // The state after the last Step, by name (trajectory.csv's state column, the video).
  virtual std::string StateName() const = 0;
  // The name it was made by ("turn", "planner").
  virtual const std::string& name() const = 0;
};

// "turn, planner": the names MakeController accepts, for help texts.
std::string ControllerChoices();
// Throws Error naming the value and the choices; the old names that were detectors (crba,
// oracle, blind) get a message saying what to write instead.
void CheckControllerName(const std::string& name);
// Makes the controller `name` with its options (each validated; the other's are not read).
// Throws Error for a bad name or invalid options.
std::unique_ptr<Controller> MakeController(const std::string& name, const TurnOptions& turn,
                                           const PlannerOptions& planner);

}  // namespace glassbot::controller
