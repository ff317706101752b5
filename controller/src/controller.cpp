// The controllers by name.
#include "glassbot/controller/controller.hpp"

#include <map>

#include "glassbot/controller/planner.hpp"
#include "glassbot/controller/turn.hpp"
#include "glassbot/error.hpp"

namespace glassbot::controller {

std::string ControllerChoices() { return "turn, planner"; }

void CheckControllerName(const std::string& name) {
  if (name == "turn" || name == "planner") return;
  const std::map<std::string, std::string> detectors = {
      {"crba", "crba"}, {"oracle", "truth"}, {"blind", "none"}};
  if (const auto old = detectors.find(name); old != detectors.end())
    throw Error("controller: '" + name + "' is a detector now: write detector " + old->second +
                " and controller turn or planner (perception and control are named apart)");
  throw Error("controller: '" + name + "' is not one of " + ControllerChoices());
}

std::unique_ptr<Controller> MakeController(const std::string& name, const TurnOptions& turn,
                                           const PlannerOptions& planner) {
  CheckControllerName(name);
  if (name == "turn") return std::make_unique<TurnController>(turn);
  return std::make_unique<Planner>(planner);
}

}  // namespace glassbot::controller
