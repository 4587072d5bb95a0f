// Time for the 2 ms control cycle and the watchdogs: the steady clock in the lab, a fake clock
// that only moves when told in tests (so nothing depends on the machine's load).
#pragma once

#include <atomic>
#include <cstdint>

namespace photomodel {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual int64_t NowUs() const = 0;
  virtual void SleepUntilUs(int64_t time_us) = 0;
};

class SteadyClock : public Clock {
 public:
  int64_t NowUs() const override;
  void SleepUntilUs(int64_t time_us) override;
};

// Thread-safe: the driver and a simulated controller on another thread may share it.
class FakeClock : public Clock {
 public:
  int64_t NowUs() const override { return now_us_.load(); }
  // Jumps to `time_us` (never backwards) without waiting.
  void SleepUntilUs(int64_t time_us) override;
  void AdvanceUs(int64_t delta_us) { now_us_ += delta_us; }

 private:
  std::atomic<int64_t> now_us_{0};
};

}  // namespace photomodel
