// Swarm selection (paper Sec. II, "an empirical rule that accounts for
// sensor heterogeneity, minimum flight duration, and minimum velocity, both
// of which are constrained by the weakest agent").
//
// Rule:
//  1. Central UAV: among UAVs without specialized payload (no sensor except
//     the navigation stereo camera), the longest flight duration, then the
//     highest max speed, then the lowest id. It flies the reference path and
//     must not be the first to run out of battery.
//  2. The other formation_size - 1 UAVs: the set that covers every required
//     sensor (together with the central UAV) and maximizes, lexicographically,
//     the weakest member's flight duration and then the weakest member's max
//     speed. Found exactly by descending bottleneck thresholds with a minimum
//     set cover (dynamic programming over sensor subsets) at each threshold;
//     free slots go to the strongest remaining eligible UAVs.
//  3. Cruise speed = weakest max speed x cruise_speed_fraction; flight-time
//     budget = weakest flight duration x (1 - reserve_fraction).
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "swarm/common/config.hpp"
#include "swarm/groundstation/fleet.hpp"

namespace swarm::groundstation {

struct SwarmRequirements {
  int formation_size = 5;                  // UAVs including the central one [-]
  std::set<std::string> required_sensors;  // each carried by at least one member
};

struct SelectionParams {
  // Followers on outer slots fly faster than the centre to close gaps after
  // an avoidance manoeuvre; 0.6 keeps 40 % headroom on the weakest agent.
  double cruise_speed_fraction = 0.6;  // [-]
  // Battery kept for return and landing contingencies; 20 % is the common
  // multirotor operating practice.
  double reserve_fraction = 0.2;  // [-]

  void load(const ConfigNode& node);
  void validate() const;
};

struct SelectedSwarm {
  std::uint16_t central_uav_id = 0;
  std::vector<std::uint16_t> member_ids;   // all members, central first, then ascending id
  double cruise_speed_m_s = 0.0;           // [m/s]
  double flight_time_budget_s = 0.0;       // [s]
  double weakest_flight_duration_s = 0.0;  // [s]
  double weakest_max_speed_m_s = 0.0;      // [m/s]
  double max_body_radius_m = 0.0;          // [m]
};

// Throws ConfigError with the reason when the fleet cannot satisfy the
// requirements (too few UAVs, no central candidate, a sensor nobody carries,
// more UAVs needed to cover the sensors than the formation has slots).
SelectedSwarm select_swarm(const std::vector<UavCapabilities>& fleet,
                           const SwarmRequirements& requirements, const SelectionParams& params);

}  // namespace swarm::groundstation
