// The PA10 without hardware: the real driver (Pa10ArcnetArm) talking to a simulated controller
// (SimulatedPa10Controller) over a socket pair, in simulated time (a FakeClock that the driver's
// cycle advances), so a move runs the same protocol, trajectory and checks as in the lab and
// takes no wall-clock time. For `arm move --simulate`, capture sessions with "kind": "simulated",
// and tests.
#pragma once

#include <memory>

#include "hw/pa10/arm.h"
#include "hw/pa10/clock.h"
#include "hw/pa10/pa10_arcnet_arm.h"
#include "hw/pa10/simulated_controller.h"

namespace photomodel {

class SimulatedArm : public Arm {
 public:
  explicit SimulatedArm(Pa10Config config = Pa10Config::Default7C(),
                        SimulatedControllerOptions controller_options = {},
                        Pa10DriverOptions driver_options = SimulationDriverOptions());
  ~SimulatedArm() override;

  std::string Describe() const override { return "simulated PA10"; }
  const Pa10Config& Config() const override { return driver_->Config(); }
  void Start() override { driver_->Start(); }
  void Stop() override { driver_->Stop(); }
  void ClearAlarm() override { driver_->ClearAlarm(); }
  ArmState State() override { return driver_->State(); }
  MoveResult MoveTo(const JointVector& target_rad, double speed_fraction) override {
    return driver_->MoveTo(target_rad, speed_fraction);
  }

  SimulatedPa10Controller& Controller() { return *controller_; }
  FakeClock& SimulatedClock() { return clock_; }

  // The driver's defaults, with a reply timeout long enough for a loaded machine: the time that
  // matters (the cycle, the watchdog) is simulated, the wait for the controller's thread is not.
  static Pa10DriverOptions SimulationDriverOptions();

 private:
  FakeClock clock_;
  std::unique_ptr<SimulatedPa10Controller> controller_;
  std::unique_ptr<Pa10ArcnetArm> driver_;
};

}  // namespace photomodel
