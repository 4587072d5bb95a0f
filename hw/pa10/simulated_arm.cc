#include "hw/pa10/simulated_arm.h"

#include "hw/pa10/transport.h"

namespace photomodel {

Pa10DriverOptions SimulatedArm::SimulationDriverOptions() {
  Pa10DriverOptions options;
  options.reply_timeout_ms = 10000;
  return options;
}

SimulatedArm::SimulatedArm(Pa10Config config, SimulatedControllerOptions controller_options,
                           Pa10DriverOptions driver_options) {
  config.Validate("simulated arm");
  auto [driver_end, controller_end] = MakeSocketPairTransports();
  controller_ = std::make_unique<SimulatedPa10Controller>(std::move(controller_end), config,
                                                          &clock_, controller_options);
  controller_->Run();
  driver_ = std::make_unique<Pa10ArcnetArm>(std::move(driver_end), std::move(config), &clock_,
                                            driver_options);
}

SimulatedArm::~SimulatedArm() {
  driver_.reset();  // closes the driver's end: the controller's thread sees the peer close
  controller_->Shutdown();
}

}  // namespace photomodel
