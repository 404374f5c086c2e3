#pragma once
// Time source for the cores. Simulation drives a ManualClock, so cores never read the wall
// clock directly and runs stay deterministic; processes on real robots use SteadyClock.
#include <chrono>

namespace fleetmap {

class Clock {
 public:
  virtual ~Clock() = default;
  // Seconds since an arbitrary epoch fixed for the clock's lifetime.
  virtual double NowSeconds() const = 0;
};

class SteadyClock final : public Clock {
 public:
  double NowSeconds() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
};

class ManualClock final : public Clock {
 public:
  explicit ManualClock(double start_seconds = 0.0) : now_(start_seconds) {}
  double NowSeconds() const override { return now_; }
  void Advance(double seconds) { now_ += seconds; }
  void Set(double seconds) { now_ = seconds; }

 private:
  double now_;
};

}  // namespace fleetmap
