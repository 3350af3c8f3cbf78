// Closed-loop planner scenarios without DDS, with ideal tracking: each UAV
// flies exactly the spline it executes (its own latest plan). Tracking by the
// geometric controller is tested with the physics in tests/agent; here the
// planner's decisions are under test, and ideal tracking makes every metric
// a property of the plans alone. Lockstep semantics as in DESIGN.md: at a
// replan tick every agent plans on the trajectories the others broadcast at
// the previous tick.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "swarm/planner/local_planner.hpp"

namespace swarm::planner::testing {

// Straight-line reference from `start` to `goal` at cruise speed with smooth
// speed ramps (cubic smoothstep, ramp_s long) at both ends; tabulated at 1 ms.
class LineReference final : public ReferenceSource {
 public:
  LineReference(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double speed_mps,
                double ramp_s, double start_time_s = 0.0)
      : start_(start), direction_((goal - start).normalized()), t0_(start_time_s) {
    const double length = (goal - start).norm();
    const double cruise_time = length / speed_mps - ramp_s;  // ramps cover ramp_s * v together
    total_ = 2.0 * ramp_s + std::max(0.0, cruise_time);
    const int n = static_cast<int>(total_ / kStep) + 2;
    s_.resize(n);
    v_.resize(n);
    double s = 0.0;
    for (int k = 0; k < n; ++k) {
      const double t = k * kStep;
      v_[k] = speed_mps * smooth(t / ramp_s) * smooth((total_ - t) / ramp_s);
      if (k > 0) s += 0.5 * (v_[k] + v_[k - 1]) * kStep;
      s_[k] = std::min(s, length);
    }
  }
  ReferenceSample sample(double t) const override {
    const double u = std::clamp(t - t0_, 0.0, total_) / kStep;
    const int k = std::min(static_cast<int>(u), static_cast<int>(s_.size()) - 2);
    const double f = u - k;
    const double s = s_[k] + f * (s_[k + 1] - s_[k]);
    const double v = v_[k] + f * (v_[k + 1] - v_[k]);
    return {start_ + s * direction_, v * direction_};
  }
  double end_time() const { return t0_ + total_; }

 private:
  static constexpr double kStep = 1e-3;  // s
  static double smooth(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
  }
  Eigen::Vector3d start_, direction_;
  double t0_, total_ = 0.0;
  std::vector<double> s_, v_;
};

// A reference shifted by a constant offset (formation slots on a line).
class OffsetReference final : public ReferenceSource {
 public:
  OffsetReference(const ReferenceSource& base, const Eigen::Vector3d& offset)
      : base_(base), offset_(offset) {}
  ReferenceSample sample(double t) const override {
    ReferenceSample s = base_.sample(t);
    s.position += offset_;
    return s;
  }

 private:
  const ReferenceSource& base_;
  Eigen::Vector3d offset_;
};

struct ScenarioAgent {
  std::uint16_t id = 0;
  std::unique_ptr<LocalPlanner> planner;
  const ReferenceSource* reference = nullptr;
  bspline::UniformBSpline executing;
};

struct ScenarioLog {
  std::vector<double> times;                            // s
  std::vector<std::vector<Eigen::Vector3d>> positions;  // [agent][sample]
  int replans = 0;
  int fallbacks = 0;
  int invalid = 0;
};

// Runs replans every replan_period_s of sim time from t = 0 to duration_s
// and samples every agent's executed position every log_period_s.
inline ScenarioLog run_scenario(std::vector<ScenarioAgent>& agents, const DistanceField* field,
                                double duration_s, double replan_period_s = 0.1,
                                double log_period_s = 0.01) {
  ScenarioLog log;
  log.positions.resize(agents.size());
  const int ticks = static_cast<int>(std::round(duration_s / replan_period_s));
  const int log_per_tick = static_cast<int>(std::round(replan_period_s / log_period_s));
  for (int tick = 0; tick < ticks; ++tick) {
    const double now = tick * replan_period_s;
    // Broadcasts of the previous tick.
    std::vector<PeerTrajectory> broadcasts;
    for (const auto& a : agents) {
      if (!a.executing.empty()) broadcasts.push_back({a.id, a.executing, true});
    }
    std::vector<bspline::UniformBSpline> next(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) {
      std::vector<PeerTrajectory> peers;
      for (const auto& b : broadcasts) {
        if (b.uav_id != agents[i].id) peers.push_back(b);
      }
      PlannerInputs in;
      in.now_s = now;
      in.current = &agents[i].executing;
      in.state.position = agents[i].reference->sample(0.0).position;
      in.reference = agents[i].reference;
      in.field = field;
      in.peers = peers;
      const PlanResult r = agents[i].planner->replan(in);
      ++log.replans;
      if (r.status == PlanStatus::kFallbackBrake) ++log.fallbacks;
      if (r.status == PlanStatus::kInvalidInput) ++log.invalid;
      next[i] = r.trajectory;
    }
    for (std::size_t i = 0; i < agents.size(); ++i) agents[i].executing = next[i];
    for (int k = 0; k < log_per_tick; ++k) {
      const double t = now + k * log_period_s;
      if (agents.front().executing.empty()) continue;
      log.times.push_back(t);
      for (std::size_t i = 0; i < agents.size(); ++i) {
        log.positions[i].push_back(agents[i].executing.evaluate(t));
      }
    }
  }
  return log;
}

}  // namespace swarm::planner::testing
