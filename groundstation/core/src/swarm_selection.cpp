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

void check_requirements(const std::vector<UavCapabilities>& fleet, const SwarmRequirements& req) {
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
}

// Rule 1: the central UAV and the others, strongest first.
struct CentralSplit {
  UavCapabilities central;
  std::vector<UavCapabilities> rest;
};

CentralSplit split_off_central(const std::vector<UavCapabilities>& fleet) {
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
  CentralSplit split{*central_it, {}};
  for (const auto& u : sorted) {
    if (u.uav_id != split.central.uav_id) split.rest.push_back(u);
  }
  return split;
}

// The sensors still needed after the central UAV, as bit positions, and the
// covers of them within the formation's other slots.
class SensorCover {
 public:
  SensorCover(const std::set<std::string>& required, const UavCapabilities& central,
              std::size_t slots)
      : slots_(slots) {
    for (const auto& s : required) {
      if (!central.sensors.count(s)) {
        const unsigned next = static_cast<unsigned>(bit_.size());
        bit_[s] = next;
      }
    }
    needed_ = bit_.empty() ? 0u : ((1u << bit_.size()) - 1u);
  }

  unsigned needed() const { return needed_; }

  // The smallest cover in `pool` regardless of the slots (nullopt: none).
  std::optional<std::vector<std::size_t>> minimum(const std::vector<UavCapabilities>& pool) const {
    std::vector<unsigned> masks;
    for (const auto& u : pool) masks.push_back(mask_of(u));
    return minimum_cover(masks, needed_);
  }

  // A pool is feasible when it has enough UAVs and a cover within the slots.
  std::optional<std::vector<std::size_t>> within_slots(
      const std::vector<UavCapabilities>& pool) const {
    if (pool.size() < slots_) return std::nullopt;
    auto cover = minimum(pool);
    if (!cover || cover->size() > slots_) return std::nullopt;
    return cover;
  }

 private:
  unsigned mask_of(const UavCapabilities& u) const {
    unsigned m = 0;
    for (const auto& s : u.sensors) {
      if (auto it = bit_.find(s); it != bit_.end()) m |= 1u << it->second;
    }
    return m;
  }

  std::map<std::string, unsigned> bit_;
  unsigned needed_ = 0;
  std::size_t slots_;
};

std::vector<UavCapabilities> pool_with(const std::vector<UavCapabilities>& rest, double min_flight,
                                       double min_speed) {
  std::vector<UavCapabilities> pool;
  for (const auto& u : rest) {
    if (u.flight_duration_s >= min_flight && u.max_speed_m_s >= min_speed) pool.push_back(u);
  }
  return pool;
}

constexpr double kNoThreshold = -std::numeric_limits<double>::infinity();

// Rule 2, first criterion: the highest flight duration threshold whose pool
// still holds a cover within the slots (nullopt: none does).
std::optional<double> bottleneck_flight(const std::vector<UavCapabilities>& rest,
                                        const SensorCover& cover) {
  std::set<double, std::greater<>> flights;
  for (const auto& u : rest) flights.insert(u.flight_duration_s);
  for (double f : flights) {
    if (cover.within_slots(pool_with(rest, f, kNoThreshold))) return f;
  }
  return std::nullopt;
}

// Rule 2, second criterion at the given flight floor: the highest speed
// threshold (capped by the central UAV's speed) with a cover within the slots.
double bottleneck_speed(const std::vector<UavCapabilities>& rest, const SensorCover& cover,
                        double flight_floor, double central_speed) {
  std::set<double, std::greater<>> speeds;
  for (const auto& u : rest) speeds.insert(u.max_speed_m_s);
  for (double s : speeds) {
    if (cover.within_slots(pool_with(rest, flight_floor, std::min(s, central_speed)))) return s;
  }
  return kNoThreshold;
}

// The cover's UAVs plus the strongest others of the pool, up to `slots`, in
// pool order.
std::vector<UavCapabilities> fill_slots(const std::vector<UavCapabilities>& pool,
                                        const std::vector<std::size_t>& cover, std::size_t slots) {
  std::vector<bool> taken(pool.size(), false);
  for (std::size_t index : cover) taken[index] = true;
  std::size_t count = cover.size();
  for (std::size_t i = 0; i < pool.size() && count < slots; ++i) {
    if (!taken[i]) {
      taken[i] = true;
      ++count;
    }
  }
  std::vector<UavCapabilities> members;
  for (std::size_t i = 0; i < pool.size(); ++i) {
    if (taken[i]) members.push_back(pool[i]);
  }
  return members;
}

// Rule 2: the formation's other members.
std::vector<UavCapabilities> choose_others(const CentralSplit& split, const SensorCover& cover,
                                           const SwarmRequirements& req, std::size_t slots) {
  const std::optional<double> best_flight = bottleneck_flight(split.rest, cover);
  if (slots > 0 && !best_flight) {
    const auto minimum = cover.minimum(split.rest);
    throw ConfigError("swarm selection: covering the sensors {" + join(req.required_sensors) +
                      "} needs " + (minimum ? std::to_string(minimum->size()) : "more") +
                      " UAVs besides the central one, but the formation has only " +
                      std::to_string(slots) + " other slots");
  }
  if (slots == 0 && cover.needed() != 0) {
    throw ConfigError("swarm selection: a formation of one UAV cannot carry the sensors {" +
                      join(req.required_sensors) + "}");
  }
  if (slots == 0) return {};
  // The central UAV caps the swarm's weakest values: demanding more than it
  // offers from the others gains nothing and would needlessly shrink the
  // pool for the speed criterion.
  const double central_speed = split.central.max_speed_m_s;
  const double flight_floor = std::min(*best_flight, split.central.flight_duration_s);
  const double best_speed = bottleneck_speed(split.rest, cover, flight_floor, central_speed);
  const std::vector<UavCapabilities> pool =
      pool_with(split.rest, flight_floor, std::min(best_speed, central_speed));
  return fill_slots(pool, *cover.within_slots(pool), slots);
}

// Rule 3: the envelope of the weakest member.
SelectedSwarm envelope(const std::vector<UavCapabilities>& chosen, const SelectionParams& params) {
  SelectedSwarm out;
  out.central_uav_id = chosen.front().uav_id;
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
  check_requirements(fleet, req);
  const CentralSplit split = split_off_central(fleet);
  const std::size_t slots = static_cast<std::size_t>(req.formation_size - 1);
  const SensorCover cover(req.required_sensors, split.central, slots);
  std::vector<UavCapabilities> chosen{split.central};
  for (UavCapabilities& u : choose_others(split, cover, req, slots)) chosen.push_back(std::move(u));
  return envelope(chosen, params);
}

}  // namespace swarm::groundstation
