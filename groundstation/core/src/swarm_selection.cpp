#include "swarm/groundstation/swarm_selection.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>

namespace swarm::groundstation {
namespace {

// Sensor subsets are bit masks; beyond this many distinct required sensors
// the 2^k cover table would be unreasonable (and no fleet needs it).
constexpr std::size_t kMaxRequiredSensors = 16;
constexpr int kMaxFormationSize = 64;

std::string join(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Strongest first: flight duration, then speed, then lower id.
bool stronger(const UavCapabilities& a, const UavCapabilities& b) {
  if (a.flight_duration_s != b.flight_duration_s) return a.flight_duration_s > b.flight_duration_s;
  if (a.max_speed_m_s != b.max_speed_m_s) return a.max_speed_m_s > b.max_speed_m_s;
  return a.uav_id < b.uav_id;
}

// Minimum-cardinality subset of `pool` covering `needed` (bit mask), or
// nullopt. Ties keep the earliest (strongest) UAVs since pool is sorted.
std::optional<std::vector<std::size_t>> minimum_cover(const std::vector<unsigned>& masks,
                                                      unsigned needed) {
  const unsigned full = needed;
  const std::size_t states = static_cast<std::size_t>(full) + 1;
  constexpr int kUnreached = std::numeric_limits<int>::max();
  std::vector<int> count(states, kUnreached);
  std::vector<std::pair<unsigned, std::size_t>> parent(states, {0, 0});
  count[0] = 0;
  for (unsigned mask = 0; mask <= full; ++mask) {
    if ((mask & ~full) != 0 || count[mask] == kUnreached) continue;
    for (std::size_t u = 0; u < masks.size(); ++u) {
      const unsigned next = mask | (masks[u] & full);
      if (next == mask || count[mask] + 1 >= count[next]) continue;
      count[next] = count[mask] + 1;
      parent[next] = {mask, u};
    }
  }
  if (count[full] == kUnreached) return std::nullopt;
  std::vector<std::size_t> chosen;
  for (unsigned mask = full; mask != 0; mask = parent[mask].first) {
    chosen.push_back(parent[mask].second);
  }
  return chosen;
}

}  // namespace

void SelectionParams::load(const ConfigNode& node) {
  node.read("cruise_speed_fraction", cruise_speed_fraction, Bounds<double>{0.05, 1.0});
  node.read("reserve_fraction", reserve_fraction, Bounds<double>{0.0, 0.9});
  node.reject_unknown_keys();
  validate();
}

void SelectionParams::validate() const {
  if (!(cruise_speed_fraction > 0.0 && cruise_speed_fraction <= 1.0)) {
    throw ConfigError("swarm selection: cruise_speed_fraction must be in (0, 1]");
  }
  if (!(reserve_fraction >= 0.0 && reserve_fraction < 1.0)) {
    throw ConfigError("swarm selection: reserve_fraction must be in [0, 1)");
  }
}

SelectedSwarm select_swarm(const std::vector<UavCapabilities>& fleet, const SwarmRequirements& req,
                           const SelectionParams& params) {
  params.validate();
  if (req.formation_size < 1 || req.formation_size > kMaxFormationSize) {
    throw ConfigError("swarm selection: formation size must be in [1, " +
                      std::to_string(kMaxFormationSize) + "], got " +
                      std::to_string(req.formation_size));
  }
  if (static_cast<int>(fleet.size()) < req.formation_size) {
    throw ConfigError("swarm selection: the formation needs " + std::to_string(req.formation_size) +
                      " UAVs but the fleet has only " + std::to_string(fleet.size()));
  }
  for (const auto& sensor : req.required_sensors) {
    const bool carried = std::any_of(fleet.begin(), fleet.end(), [&](const UavCapabilities& u) {
      return u.sensors.count(sensor) > 0;
    });
    if (!carried) {
      throw ConfigError("swarm selection: no UAV in the fleet carries the required sensor '" +
                        sensor + "'");
    }
  }
  if (req.required_sensors.size() > kMaxRequiredSensors) {
    throw ConfigError("swarm selection: at most " + std::to_string(kMaxRequiredSensors) +
                      " distinct required sensors are supported");
  }

  // 1. Central UAV.
  std::vector<UavCapabilities> sorted = fleet;
  std::sort(sorted.begin(), sorted.end(), stronger);
  const auto central_it = std::find_if(sorted.begin(), sorted.end(), [](const UavCapabilities& u) {
    return !u.has_specialized_payload();
  });
  if (central_it == sorted.end()) {
    throw ConfigError(
        "swarm selection: every UAV carries a specialized payload; the central UAV must carry "
        "only the navigation camera");
  }
  const UavCapabilities central = *central_it;
  std::vector<UavCapabilities> rest;
  for (const auto& u : sorted) {
    if (u.uav_id != central.uav_id) rest.push_back(u);
  }

  // Sensors still needed after the central UAV, as bit positions.
  std::map<std::string, unsigned> bit;
  for (const auto& s : req.required_sensors) {
    if (!central.sensors.count(s)) {
      const unsigned next = static_cast<unsigned>(bit.size());
      bit[s] = next;
    }
  }
  const unsigned needed = bit.empty() ? 0u : ((1u << bit.size()) - 1u);
  auto mask_of = [&](const UavCapabilities& u) {
    unsigned m = 0;
    for (const auto& s : u.sensors) {
      if (auto it = bit.find(s); it != bit.end()) m |= 1u << it->second;
    }
    return m;
  };
  const std::size_t slots = static_cast<std::size_t>(req.formation_size - 1);

  // A pool is feasible when it has enough UAVs and a cover within the slots.
  auto cover_within_slots =
      [&](const std::vector<UavCapabilities>& pool) -> std::optional<std::vector<std::size_t>> {
    if (pool.size() < slots) return std::nullopt;
    std::vector<unsigned> masks;
    for (const auto& u : pool) masks.push_back(mask_of(u));
    auto cover = minimum_cover(masks, needed);
    if (!cover || cover->size() > slots) return std::nullopt;
    return cover;
  };
  auto pool_with = [&](double min_flight, double min_speed) {
    std::vector<UavCapabilities> pool;
    for (const auto& u : rest) {
      if (u.flight_duration_s >= min_flight && u.max_speed_m_s >= min_speed) pool.push_back(u);
    }
    return pool;
  };

  // 2. Bottleneck thresholds, flight duration first, then speed.
  std::set<double, std::greater<>> flights, speeds;
  for (const auto& u : rest) {
    flights.insert(u.flight_duration_s);
    speeds.insert(u.max_speed_m_s);
  }
  const double lowest = -std::numeric_limits<double>::infinity();
  std::optional<double> best_flight;
  for (double f : flights) {
    if (cover_within_slots(pool_with(f, lowest))) {
      best_flight = f;
      break;
    }
  }
  if (slots > 0 && !best_flight) {
    std::vector<unsigned> masks;
    for (const auto& u : rest) masks.push_back(mask_of(u));
    const auto cover = minimum_cover(masks, needed);
    throw ConfigError("swarm selection: covering the sensors {" + join(req.required_sensors) +
                      "} needs " + (cover ? std::to_string(cover->size()) : "more") +
                      " UAVs besides the central one, but the formation has only " +
                      std::to_string(slots) + " other slots");
  }
  if (slots == 0 && needed != 0) {
    throw ConfigError("swarm selection: a formation of one UAV cannot carry the sensors {" +
                      join(req.required_sensors) + "}");
  }
  std::vector<UavCapabilities> chosen{central};
  if (slots > 0) {
    // The central UAV caps the swarm's weakest values: demanding more than it
    // offers from the others gains nothing and would needlessly shrink the
    // pool for the speed criterion.
    const double flight_floor = std::min(*best_flight, central.flight_duration_s);
    double best_speed = lowest;
    for (double s : speeds) {
      if (cover_within_slots(pool_with(flight_floor, std::min(s, central.max_speed_m_s)))) {
        best_speed = s;
        break;
      }
    }
    const std::vector<UavCapabilities> pool =
        pool_with(flight_floor, std::min(best_speed, central.max_speed_m_s));
    const auto cover = cover_within_slots(pool);
    std::vector<bool> taken(pool.size(), false);
    for (std::size_t index : *cover) taken[index] = true;
    std::size_t count = cover->size();
    for (std::size_t i = 0; i < pool.size() && count < slots; ++i) {
      if (!taken[i]) {
        taken[i] = true;
        ++count;
      }
    }
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (taken[i]) chosen.push_back(pool[i]);
    }
  }

  // 3. Envelope of the weakest member.
  SelectedSwarm out;
  out.central_uav_id = central.uav_id;
  out.weakest_flight_duration_s = std::numeric_limits<double>::infinity();
  out.weakest_max_speed_m_s = std::numeric_limits<double>::infinity();
  for (const auto& u : chosen) {
    out.member_ids.push_back(u.uav_id);
    out.weakest_flight_duration_s = std::min(out.weakest_flight_duration_s, u.flight_duration_s);
    out.weakest_max_speed_m_s = std::min(out.weakest_max_speed_m_s, u.max_speed_m_s);
    out.max_body_radius_m = std::max(out.max_body_radius_m, u.body_radius_m);
  }
  std::sort(out.member_ids.begin() + 1, out.member_ids.end());
  out.cruise_speed_m_s = out.weakest_max_speed_m_s * params.cruise_speed_fraction;
  out.flight_time_budget_s = out.weakest_flight_duration_s * (1.0 - params.reserve_fraction);
  return out;
}

}  // namespace swarm::groundstation
