// Formation deviation against the central UAV of the moment: a synthetic
// run whose central is lost part-way, answers computed by hand below.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "swarm/metrics/central_timeline.hpp"
#include "swarm/metrics/deviation_series.hpp"
#include "swarm/metrics/mission_metrics.hpp"

namespace swarm::metrics {
namespace {

constexpr double kTick_s = 0.1;  // s
constexpr int kTicks = 200;      // 20 s of route
constexpr int kLossTick = 50;    // the central is lost at t = 5 s

truthlog::StateRecord state(double t, uint16_t id, const Eigen::Vector3d& p, bool failsafe) {
  truthlog::StateRecord s;
  s.time = t;
  s.uav_id = id;
  s.position = p;
  s.failsafe = failsafe;
  return s;
}

ReferenceSample reference(double t, uint16_t id, const Eigen::Vector3d& global) {
  ReferenceSample r;
  r.time = t;
  r.uav_id = id;
  r.state = "EXECUTING";
  r.global_valid = true;
  r.global = global;
  r.reference = global;
  return r;
}

// Members by slot: UAV 1 at the centre, UAV 2 3 m left, UAV 3 2 m right. The
// election after UAV 1's loss takes UAV 3 (the slot nearest the centre),
// not the lowest id.
const std::vector<Member> kMembers = {{1, 0}, {2, -3000}, {3, -2000}};

// The formation flies +x at 1 m/s. UAV 1 is declared failed at t = 5 s
// (failsafe from then on); its reference log ends there and its body drops
// out of the formation (descends and stops). UAV 3 flies its slot exactly.
// UAV 2 flies its slot exactly until 5 s, then 0.4 m further left: against
// the new central UAV 3 (d0 = 5 m) that is e = 0.4 m.
struct LossRun {
  truthlog::TruthLog truth;
  std::map<uint16_t, std::vector<ReferenceSample>> refs;

  LossRun() {
    for (int k = 0; k < kTicks; ++k) {
      const double t = k * kTick_s;
      const Eigen::Vector3d c(t, 0.0, 2.0);
      const Eigen::Vector3d slot2 = c + Eigen::Vector3d(0.0, 3.0, 0.0);
      const Eigen::Vector3d slot3 = c + Eigen::Vector3d(0.0, -2.0, 0.0);
      const bool lost = k >= kLossTick;
      const Eigen::Vector3d body(kLossTick * kTick_s, 0.0, 0.1);
      truth.states.push_back(state(t, 1, lost ? body : c, lost));
      truth.states.push_back(
          state(t, 2, lost ? slot2 + Eigen::Vector3d(0.0, 0.4, 0.0) : slot2, false));
      truth.states.push_back(state(t, 3, slot3, false));
      if (!lost) refs[1].push_back(reference(t, 1, c));
      refs[2].push_back(reference(t, 2, slot2));
      refs[3].push_back(reference(t, 3, slot3));
    }
  }
};

TEST(CentralTimeline, TheCentralsLossElectsTheSlotNearestTheCentre) {
  const LossRun run;
  const CentralTimeline central = central_timeline(run.truth, kMembers, 1);
  ASSERT_EQ(central.spans().size(), 2u);
  EXPECT_EQ(central.spans()[0].central_id, 1);
  EXPECT_EQ(central.spans()[1].central_id, 3);
  EXPECT_NEAR(central.spans()[1].from_s, kLossTick * kTick_s, 1e-12);
  EXPECT_EQ(central.at(4.9), 1);
  EXPECT_EQ(central.at(5.0), 3) << "the new central holds from the loss's tick";
  EXPECT_EQ(central.at(19.9), 3);
}

TEST(CentralTimeline, ARejoinedFormerCentralDoesNotTakeTheRoleBack) {
  // UAV 1 lost at 1 s, readmitted at 2 s; UAV 3 (central since 1 s) lost at
  // 3 s: UAV 1, live again and nearest the centre, is elected then.
  truthlog::TruthLog truth;
  for (int k = 0; k < 40; ++k) {
    const double t = k * kTick_s;
    truth.states.push_back(state(t, 1, Eigen::Vector3d::Zero(), t >= 1.0 - 1e-9 && t < 2.0 - 1e-9));
    truth.states.push_back(state(t, 2, Eigen::Vector3d::Zero(), false));
    truth.states.push_back(state(t, 3, Eigen::Vector3d::Zero(), t >= 3.0 - 1e-9));
  }
  const CentralTimeline central = central_timeline(truth, kMembers, 1);
  ASSERT_EQ(central.spans().size(), 3u);
  EXPECT_EQ(central.at(0.5), 1);
  EXPECT_EQ(central.at(1.0), 3);
  EXPECT_EQ(central.at(2.5), 3) << "UAV 1 is live again but the role stays with UAV 3";
  EXPECT_EQ(central.at(3.0), 1);
}

TEST(CentralTimeline, NoLossKeepsTheFirstCentral) {
  truthlog::TruthLog truth;
  for (int k = 0; k < 10; ++k) {
    for (uint16_t id = 1; id <= 3; ++id)
      truth.states.push_back(state(k * kTick_s, id, Eigen::Vector3d::Zero(), id == 2 && k > 4));
  }
  const CentralTimeline central = central_timeline(truth, kMembers, 1);
  ASSERT_EQ(central.spans().size(), 1u) << "a member's loss changes no role";
  EXPECT_EQ(central.at(100.0), 1);
}

TEST(CentralTimeline, RejectsSpansOutOfOrder) {
  EXPECT_THROW(CentralTimeline(std::vector<CentralSpan>{}), std::invalid_argument);
  EXPECT_THROW(CentralTimeline(std::vector<CentralSpan>{{2.0, 1}, {1.0, 2}}),
               std::invalid_argument);
}

TEST(FormationDeviationAfterReElection, MeasuredAgainstTheNewCentral) {
  const LossRun run;
  const MissionMetrics m =
      compute_metrics(run.truth, run.refs, central_timeline(run.truth, kMembers, 1));
  ASSERT_EQ(m.uavs.size(), 3u);
  ASSERT_EQ(m.central_spans.size(), 2u);
  const UavMetrics& u1 = m.uavs[0];
  const UavMetrics& u2 = m.uavs[1];
  const UavMetrics& u3 = m.uavs[2];
  EXPECT_TRUE(u1.central);
  EXPECT_FALSE(u2.central);
  EXPECT_TRUE(u3.central);
  // UAV 2: 50 samples against UAV 1 (e = 0, d0 = 3 m), 150 against UAV 3
  // (e = 0.4 m of d0 = 5 m = 8 %): the whole route counts.
  EXPECT_EQ(u2.formation_samples, static_cast<std::size_t>(kTicks));
  EXPECT_NEAR(u2.desired_distance_m, 3.0, 1e-12) << "d0 against the first central";
  EXPECT_NEAR(u2.formation_dev_mean_m, 0.4 * (kTicks - kLossTick) / kTicks, 1e-9);
  EXPECT_NEAR(u2.formation_dev_max_m, 0.4, 1e-9);
  EXPECT_NEAR(u2.formation_dev_mean_pct, 8.0 * (kTicks - kLossTick) / kTicks, 1e-7);
  // UAV 3 is measured against UAV 1 until it becomes central itself.
  EXPECT_EQ(u3.formation_samples, static_cast<std::size_t>(kLossTick));
  EXPECT_NEAR(u3.formation_dev_max_m, 0.0, 1e-9);
  EXPECT_EQ(u1.formation_samples, 0u);
  EXPECT_EQ(u1.route_samples, static_cast<std::size_t>(kLossTick));

  // With the first central only (the old measure), UAV 2's formation
  // deviation ends with UAV 1's reference log: 50 samples, all e = 0.
  const MissionMetrics fixed = compute_metrics(run.truth, run.refs, CentralTimeline(1));
  EXPECT_EQ(fixed.uavs[1].formation_samples, static_cast<std::size_t>(kLossTick));
  EXPECT_NEAR(fixed.uavs[1].formation_dev_max_m, 0.0, 1e-9);
}

TEST(FormationDeviationAfterReElection, EachSampleNamesItsCentralAndD0) {
  const LossRun run;
  const auto series =
      deviation_series(run.truth, run.refs, central_timeline(run.truth, kMembers, 1));
  const DeviationSeries& s2 = series.at(2);
  ASSERT_EQ(s2.samples.size(), static_cast<std::size_t>(kTicks));
  for (const DeviationSample& d : s2.samples) {
    const bool after = d.time >= kLossTick * kTick_s - 1e-9;
    EXPECT_EQ(d.central_id, after ? 3 : 1) << "t = " << d.time;
    EXPECT_NEAR(d.desired_distance_m, after ? 5.0 : 3.0, 1e-12) << "t = " << d.time;
  }
}

TEST(FormationMembers, CapabilityIsTheSlotsClosenessToTheCentre) {
  formation::FormationSpec spec;  // the paper's square of 4 m with a centre
  spec.uav_count = 5;
  const std::vector<Member> members = formation_members(spec, {1, 2, 3, 4, 5}, 1);
  ASSERT_EQ(members.size(), 5u);
  std::map<uint16_t, int64_t> capability;
  for (const Member& m : members) capability[m.id] = m.capability;
  EXPECT_EQ(capability.at(1), 0);
  for (uint16_t id = 2; id <= 5; ++id) EXPECT_EQ(capability.at(id), -2828) << id;  // 2*sqrt(2) m
}

}  // namespace
}  // namespace swarm::metrics
