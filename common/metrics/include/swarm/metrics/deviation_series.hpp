// Formation and trajectory deviation of each UAV over time (DESIGN.md
// "measured outcomes"): the samples that compute_metrics() averages, kept
// for plots (formation deviation over time) and for checks.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

#include "swarm/metrics/central_timeline.hpp"
#include "swarm/metrics/mission_metrics.hpp"
#include "swarm/truthlog/records.hpp"

namespace swarm::metrics {

struct DeviationSample {
  double time = 0.0;          // s, simulation time
  double trajectory_m = 0.0;  // ||p_ref,i(t) - p_i(t)||
  // The paper's own reading of Eq. 8: the executed local plan's reference
  // against the initial global reference at the same time.
  double plan_m = 0.0;  // ||p_exec,i(t) - p_ref,i(t)||
  // The cross-track part: from the flown position to the nearest point of
  // UAV i's initial global path, with no time index.
  double cross_track_m = 0.0;
  // Formation deviation against the central UAV c of the moment: false
  // when UAV i is itself central then, or c has no route reference at t.
  bool has_formation = false;
  uint16_t central_id = 0;          // c at this instant
  double desired_distance_m = 0.0;  // d0_i against c
  double formation_m = 0.0;         // | ||p_i - p_c|| - d0_i |
};

struct DeviationSeries {
  // d0_i against the mission's first central: the median distance of the
  // two global references (each sample holds the d0 it used).
  double desired_distance_m = 0.0;
  std::vector<DeviationSample> samples;  // ascending time, route instants only
};

// One entry per UAV of `references`. Samples are instants on UAV i's route
// (global_valid) for which the truth log holds p_i; the initial global path
// of the cross-track deviation is the polyline of those route instants'
// global references. d0 against a central c is the median distance of the
// two global references over the instants both are on the route.
std::map<uint16_t, DeviationSeries> deviation_series(
    const truthlog::TruthLog& truth,
    const std::map<uint16_t, std::vector<ReferenceSample>>& references,
    const CentralTimeline& central);

}  // namespace swarm::metrics
