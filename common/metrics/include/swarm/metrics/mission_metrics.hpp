// The measured outcomes of DESIGN.md, computed from a run's logs:
//
// - formation deviation of UAV i (paper Eq. 7, Table I):
//     e_i(t) = | ||p_i(t) - p_c(t)|| - d0_i |   over the route,
//   c the central UAV of the moment (after a re-election, the new one:
//   central_timeline.hpp), d0_i the desired distance, i.e. the distance
//   between the two UAVs' global references (a rotated slot offset keeps its
//   length);
// - trajectory deviation of UAV i (paper Eq. 8, Table II):
//     ||p_ref,i(t) - p_i(t)||   against the initial global reference
//   (the headline), and beside it the paper's own reading (the executed
//   local plan's reference against the initial global reference) and the
//   cross-track part (distance to the nearest point of the initial path);
// - path length per UAV and collisions.
//
// p comes from simworld's ground-truth log, the references from each agent's
// reference log (docs/logs.md). Samples are matched by simulation time.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "swarm/truthlog/records.hpp"

namespace swarm::metrics {

class CentralTimeline;
struct CentralSpan;

// One row of an agent's reference log.
struct ReferenceSample {
  double time = 0.0;
  uint16_t uav_id = 0;
  std::string state;
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();  // executed reference
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();
  bool global_valid = false;                         // inside the route
  Eigen::Vector3d global = Eigen::Vector3d::Zero();  // initial global reference
};

// Reads reference-<id>.csv; throws std::runtime_error naming file and line.
std::vector<ReferenceSample> read_reference_log(const std::string& path);

struct UavMetrics {
  uint16_t uav_id = 0;
  bool central = false;             // central during at least one span
  double desired_distance_m = 0.0;  // d0_i against the mission's first central
  double formation_dev_mean_m = 0.0;
  // Mean of e_i / d0_i in per cent, d0_i against the central of each
  // sample (0 without formation samples).
  double formation_dev_mean_pct = 0.0;
  std::size_t formation_samples = 0;  // samples against a central other than UAV i
  double formation_dev_max_m = 0.0;
  double traj_dev_mean_m = 0.0;
  double traj_dev_max_m = 0.0;
  double plan_dev_mean_m = 0.0;  // executed plan vs initial global reference
  double plan_dev_max_m = 0.0;
  double cross_track_mean_m = 0.0;  // flown position vs nearest point of the initial path
  double cross_track_max_m = 0.0;
  double path_length_m = 0.0;
  std::size_t route_samples = 0;  // samples that entered the deviations
};

struct MissionMetrics {
  std::vector<UavMetrics> uavs;  // ascending id
  // Which central each span of Table I used (ascending; the first span also
  // covers the time before it).
  std::vector<CentralSpan> central_spans;
  int collisions = 0;
  double route_start_s = 0.0;
  double route_end_s = 0.0;
};

// `references` maps uav id -> its reference log. Formation deviation is
// taken at times when both UAV i and the central UAV of that moment are on
// the route.
MissionMetrics compute_metrics(const truthlog::TruthLog& truth,
                               const std::map<uint16_t, std::vector<ReferenceSample>>& references,
                               const CentralTimeline& central);

}  // namespace swarm::metrics
