#include "swarm/runtime/tick_rules.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/perception/peer_mask.hpp"

namespace swarm::agent {
namespace {

// Periods are counted on the grid k * period; a tick time within this
// fraction of a period below a grid point counts as on it (tick times are
// sums of dt and carry rounding).
constexpr double kOdometryGridSlack = 1e-6;

}  // namespace

std::vector<Eigen::Vector3d> landing_obstacles(
    uint16_t self, std::span<const uint16_t> live_members,
    const std::map<uint16_t, Eigen::Vector3d>& predicted_rest,
    const std::map<uint16_t, GroundSighting>& sightings) {
  std::vector<Eigen::Vector3d> spots;
  for (const auto& [id, rest] : predicted_rest) spots.push_back(rest);
  for (const auto& [id, seen] : sightings) {
    if (id == self || std::find(live_members.begin(), live_members.end(), id) != live_members.end())
      continue;
    if (seen.touched_down || !predicted_rest.count(id)) spots.push_back(seen.position);
  }
  return spots;
}

const bspline::UniformBSpline* plan_at_or_below(const PlanHistory& history, uint32_t seq) {
  auto it = history.upper_bound(seq);
  if (it == history.begin()) return nullptr;
  return &std::prev(it)->second;
}

PlanCoverage plan_coverage(const perception::LocalMap& map, const bspline::UniformBSpline& plan,
                           double from_s, double step_s) {
  PlanCoverage c;
  if (plan.empty() || !(step_s > 0.0)) return c;
  const double start = std::max(from_s, plan.start_time());
  const double end = plan.end_time();
  for (int k = 0; start + k * step_s <= end + 1e-9; ++k) {
    ++c.samples;
    const Eigen::Vector3d p = plan.evaluate(std::min(start + k * step_s, end));
    if (map.voxel_class(p) == perception::VoxelClass::kUnknown) ++c.unobserved;
  }
  return c;
}

bool maps_depth_in(MissionState state) {
  switch (state) {
    case MissionState::kBoot:
    case MissionState::kReady:
    case MissionState::kMissionReceived:
    case MissionState::kTakeoff:
    case MissionState::kLanded:
    case MissionState::kStandby:
    case MissionState::kRejected:
      return false;
    case MissionState::kExecuting:
    case MissionState::kReturnHome:
    case MissionState::kLanding:
    case MissionState::kFailsafe:
    case MissionState::kAborted:
      return true;
  }
  return false;
}

int mask_peers(perception::DepthImage& image, std::span<const planner::PeerTrajectory> peers,
               double radius_m) {
  std::vector<Eigen::Vector3d> centres;
  for (const planner::PeerTrajectory& p : peers)
    centres.push_back(p.spline.evaluate(image.stamp_s, 0));
  return perception::mask_spheres(image, centres, radius_m);
}

bool OdometryGrid::due(double sim_time) {
  const bool due = period_s_ <= 0.0 || sim_time >= next_s_ - kOdometryGridSlack * period_s_;
  if (!due) return false;
  if (period_s_ > 0.0)
    next_s_ = (std::floor(sim_time / period_s_ + kOdometryGridSlack) + 1.0) * period_s_;
  return true;
}

}  // namespace swarm::agent
