// When each voxel of the local map first turned occupied, by a peer's update
// and by the own camera: the record that shows whether collective perception
// put an obstacle into the map before the own camera saw it. Fed from
// LocalMap's occupied log; one entry per voxel ever occupied.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <span>
#include <unordered_map>

#include "swarm/perception/local_map.hpp"

namespace swarm::perception {

class MapProvenance {
 public:
  struct First {
    double peer_s = std::numeric_limits<double>::quiet_NaN();  // NaN: never from a peer
    double own_s = std::numeric_limits<double>::quiet_NaN();   // NaN: never from the own camera
  };

  // Records the events of one tick at simulated time t_s (only the first
  // time per voxel and source counts).
  void note(std::span<const OccupiedEvent> events, double t_s);

  std::size_t size() const { return first_.size(); }
  // First times of global voxel g; nullopt if it was never occupied.
  std::optional<First> first(const Eigen::Vector3i& g) const;

  // CSV: header `x,y,z,first_peer_s,first_own_s`, one row per voxel (its
  // centre in metres at `resolution_m`, empty time for never), sorted by
  // voxel so that two runs compare line by line.
  void write_csv(std::ostream& out, double resolution_m) const;

 private:
  std::unordered_map<std::uint64_t, First> first_;
};

}  // namespace swarm::perception
