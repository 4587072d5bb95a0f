#include "hw/pa10/clock.h"

#include <chrono>
#include <thread>

namespace photomodel {

int64_t SteadyClock::NowUs() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void SteadyClock::SleepUntilUs(int64_t time_us) {
  std::this_thread::sleep_until(
      std::chrono::steady_clock::time_point(std::chrono::microseconds(time_us)));
}

void FakeClock::SleepUntilUs(int64_t time_us) {
  int64_t now = now_us_.load();
  while (now < time_us && !now_us_.compare_exchange_weak(now, time_us)) {
  }
}

}  // namespace photomodel
