// Where a process takes its time from: simulation time from sim/clock in
// lockstep or real-time simulation, the wall clock when no simulator runs.
// Core code never asks a clock itself; the node passes times in.
#pragma once

#include <atomic>
#include <chrono>

namespace swarm {

class Clock {
 public:
  virtual ~Clock() = default;
  // Seconds on this clock; only meaningful once valid().
  virtual double now() const = 0;
  virtual bool valid() const = 0;
};

// Monotonic wall time in seconds since the clock was created.
class WallClock final : public Clock {
 public:
  WallClock() : origin_(std::chrono::steady_clock::now()) {}
  double now() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - origin_).count();
  }
  bool valid() const override { return true; }

 private:
  std::chrono::steady_clock::time_point origin_;
};

// Simulation time, advanced by the node from each sim/clock sample. Never
// goes backwards: an older sample (reordered or replayed) is ignored.
class SimClock final : public Clock {
 public:
  // Returns false (and keeps the time) when `sim_time` is older than now.
  bool update(double sim_time) {
    if (valid_ && sim_time < time_) return false;
    time_ = sim_time;
    valid_ = true;
    return true;
  }
  double now() const override { return time_; }
  bool valid() const override { return valid_; }

 private:
  double time_ = 0.0;
  bool valid_ = false;
};

}  // namespace swarm
