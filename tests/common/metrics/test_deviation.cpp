// Formation deviation (paper Eq. 7) and trajectory deviation (Eq. 8) on a
// synthetic run whose answers are computed by hand below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "swarm/metrics/deviation_series.hpp"
#include "swarm/metrics/mission_metrics.hpp"

namespace swarm::metrics {
namespace {

constexpr double kTick_s = 0.01;  // s, the control period of the logs
constexpr int kTicks = 100;

truthlog::StateRecord state(double t, uint16_t id, const Eigen::Vector3d& p) {
  truthlog::StateRecord s;
  s.time = t;
  s.uav_id = id;
  s.position = p;
  return s;
}

ReferenceSample reference(double t, uint16_t id, bool valid, const Eigen::Vector3d& global) {
  ReferenceSample r;
  r.time = t;
  r.uav_id = id;
  r.state = "EXECUTING";
  r.global_valid = valid;
  r.global = global;
  return r;
}

// Central UAV 1 flies its reference exactly along +x. UAV 2's slot is 2 m to
// the left (d0 = 2); during the first half it is 0.5 m too far left
// (distance 2.5: e = 0.5, trajectory error 0.5), in the second half exactly
// on its slot. UAV 3's slot is 3 m above, it flies 0.3 m low all the time
// (e = 0.3), and its first 20 ticks are before its route (global_valid = 0)
// where it is far off: they must not count.
struct SyntheticRun {
  truthlog::TruthLog truth;
  std::map<uint16_t, std::vector<ReferenceSample>> refs;

  SyntheticRun() {
    for (int k = 0; k < kTicks; ++k) {
      const double t = k * kTick_s;
      const Eigen::Vector3d c(0.5 * t, 0.0, 2.0);
      const Eigen::Vector3d slot2 = c + Eigen::Vector3d(0.0, 2.0, 0.0);
      const Eigen::Vector3d slot3 = c + Eigen::Vector3d(0.0, 0.0, 3.0);
      truth.states.push_back(state(t, 1, c));
      truth.states.push_back(
          state(t, 2, k < kTicks / 2 ? slot2 + Eigen::Vector3d(0, 0.5, 0) : slot2));
      const bool route3 = k >= 20;
      truth.states.push_back(
          state(t, 3, route3 ? slot3 - Eigen::Vector3d(0, 0, 0.3) : Eigen::Vector3d(50, 50, 0)));
      refs[1].push_back(reference(t, 1, true, c));
      refs[2].push_back(reference(t, 2, true, slot2));
      refs[3].push_back(reference(t, 3, route3, slot3));
    }
  }
};

TEST(FormationDeviation, HandComputedMeanPercentAndMax) {
  const SyntheticRun run;
  const MissionMetrics m = compute_metrics(run.truth, run.refs, CentralTimeline(1));
  ASSERT_EQ(m.uavs.size(), 3u);
  const UavMetrics& u1 = m.uavs[0];
  const UavMetrics& u2 = m.uavs[1];
  const UavMetrics& u3 = m.uavs[2];
  EXPECT_TRUE(u1.central);
  EXPECT_DOUBLE_EQ(u1.formation_dev_mean_m, 0.0);
  EXPECT_DOUBLE_EQ(u1.formation_dev_max_m, 0.0);
  EXPECT_NEAR(u2.desired_distance_m, 2.0, 1e-12);
  // 50 ticks at 0.5 m, 50 at 0: mean 0.25 m = 12.5 % of 2 m, max 0.5 m.
  EXPECT_NEAR(u2.formation_dev_mean_m, 0.25, 1e-9);
  EXPECT_NEAR(u2.formation_dev_mean_pct, 12.5, 1e-7);
  EXPECT_NEAR(u2.formation_dev_max_m, 0.5, 1e-9);
  EXPECT_NEAR(u3.desired_distance_m, 3.0, 1e-12);
  EXPECT_NEAR(u3.formation_dev_mean_m, 0.3, 1e-9);
  EXPECT_NEAR(u3.formation_dev_mean_pct, 10.0, 1e-7);
  EXPECT_NEAR(u3.formation_dev_max_m, 0.3, 1e-9);
  EXPECT_EQ(u3.route_samples, static_cast<std::size_t>(kTicks - 20));
}

TEST(TrajectoryDeviation, HandComputedMeanAndMax) {
  const SyntheticRun run;
  const MissionMetrics m = compute_metrics(run.truth, run.refs, CentralTimeline(1));
  EXPECT_DOUBLE_EQ(m.uavs[0].traj_dev_mean_m, 0.0);
  EXPECT_NEAR(m.uavs[1].traj_dev_mean_m, 0.25, 1e-9);
  EXPECT_NEAR(m.uavs[1].traj_dev_max_m, 0.5, 1e-9);
  // The far-off samples before the route would give ~50 m: excluded.
  EXPECT_NEAR(m.uavs[2].traj_dev_mean_m, 0.3, 1e-9);
  EXPECT_NEAR(m.uavs[2].traj_dev_max_m, 0.3, 1e-9);
  EXPECT_NEAR(m.route_start_s, 0.0, 1e-12);
  EXPECT_NEAR(m.route_end_s, (kTicks - 1) * kTick_s, 1e-12);
}

TEST(TrajectoryDeviation, FormationDeviationIsNotTrajectoryDeviation) {
  // Both UAVs shifted by the same vector: the formation is intact (e = 0)
  // but each is 1 m off its reference.
  SyntheticRun run;
  for (auto& s : run.truth.states) {
    if (s.uav_id != 3) s.position += Eigen::Vector3d(1.0, 0.0, 0.0);
    if (s.uav_id == 2) s.position.y() = 2.0;  // on its slot relative to the centre
  }
  const MissionMetrics m = compute_metrics(run.truth, run.refs, CentralTimeline(1));
  EXPECT_NEAR(m.uavs[1].formation_dev_max_m, 0.0, 1e-9);
  EXPECT_NEAR(m.uavs[1].traj_dev_mean_m, 1.0, 1e-9);
  EXPECT_NEAR(m.uavs[0].traj_dev_mean_m, 1.0, 1e-9);
}

TEST(TrajectoryDeviation, PathLengthIsTheSumOfSteps) {
  const SyntheticRun run;
  const MissionMetrics m = compute_metrics(run.truth, run.refs, CentralTimeline(1));
  // UAV 1: 99 steps of 0.005 m along x.
  EXPECT_NEAR(m.uavs[0].path_length_m, 99 * 0.005, 1e-9);
  // UAV 2: the same plus one 0.5 m step back to its slot at tick 50.
  EXPECT_NEAR(m.uavs[1].path_length_m, 99 * 0.005 + std::hypot(0.005, 0.5) - 0.005, 1e-9);
}

TEST(DeviationSeries, MatchesTheMeansAndSkipsMissingTruth) {
  SyntheticRun run;
  // Drop UAV 2's truth at tick 10: that instant has no sample.
  std::erase_if(run.truth.states, [](const truthlog::StateRecord& s) {
    return s.uav_id == 2 && std::abs(s.time - 10 * kTick_s) < 1e-9;
  });
  const auto series = deviation_series(run.truth, run.refs, CentralTimeline(1));
  const auto& s2 = series.at(2).samples;
  ASSERT_EQ(s2.size(), static_cast<std::size_t>(kTicks - 1));
  double sum = 0.0;
  for (const auto& s : s2) {
    ASSERT_TRUE(s.has_formation);
    sum += s.formation_m;
  }
  EXPECT_NEAR(sum, 49 * 0.5, 1e-9);
  for (std::size_t i = 1; i < s2.size(); ++i) EXPECT_LT(s2[i - 1].time, s2[i].time);
}

// Beside the strict Eq. 8: the executed plan against the initial global
// reference, and the cross-track distance to the initial path. UAV 1's
// global reference runs along +x at 0.5 m/s; it flies 0.2 s late on the
// path for the first half (on the path: cross-track 0), then 0.3 m to the
// side of it (cross-track 0.3 m: the path runs on past the foot); its
// executed plan is 0.4 m to the side of the global reference throughout.
TEST(TrajectoryDeviation, ExecutedPlanAndCrossTrackReadings) {
  truthlog::TruthLog truth;
  std::map<uint16_t, std::vector<ReferenceSample>> refs;
  auto global = [](double t) { return Eigen::Vector3d(0.5 * t, 0.0, 2.0); };
  constexpr double kLag_s = 0.2;
  for (int k = 0; k < kTicks; ++k) {
    const double t = k * kTick_s;
    const Eigen::Vector3d side =
        k >= kTicks / 2 ? Eigen::Vector3d(0, 0.3, 0) : Eigen::Vector3d::Zero();
    truth.states.push_back(state(t, 1, global(std::max(t - kLag_s, 0.0)) + side));
    ReferenceSample r = reference(t, 1, true, global(t));
    r.reference = global(t) + Eigen::Vector3d(0, 0.4, 0);
    refs[1].push_back(r);
  }
  const MissionMetrics m = compute_metrics(truth, refs, CentralTimeline(1));
  ASSERT_EQ(m.uavs.size(), 1u);
  const UavMetrics& u = m.uavs[0];
  EXPECT_NEAR(u.plan_dev_mean_m, 0.4, 1e-9);
  EXPECT_NEAR(u.plan_dev_max_m, 0.4, 1e-9);
  EXPECT_NEAR(u.cross_track_mean_m, 0.15, 1e-9);
  EXPECT_NEAR(u.cross_track_max_m, 0.3, 1e-9);
  // The strict reading counts the lag too: 0.1 m behind on the path, and
  // sqrt(0.1^2 + 0.3^2) beside it.
  EXPECT_NEAR(u.traj_dev_max_m, std::hypot(0.1, 0.3), 1e-9);
}

}  // namespace
}  // namespace swarm::metrics
