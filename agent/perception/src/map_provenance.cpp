#include "swarm/perception/map_provenance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "swarm/perception/peer_hold.hpp"

namespace swarm::perception {

void MapProvenance::note(std::span<const OccupiedEvent> events, double t_s) {
  for (const OccupiedEvent& e : events) {
    const std::optional<std::uint64_t> key = PeerHold::key_of(e.voxel);
    if (!key) continue;
    First& f = first_[*key];
    double& slot = e.from_peer ? f.peer_s : f.own_s;
    if (std::isnan(slot)) slot = t_s;
  }
}

std::optional<MapProvenance::First> MapProvenance::first(const Eigen::Vector3i& g) const {
  const std::optional<std::uint64_t> key = PeerHold::key_of(g);
  if (!key) return std::nullopt;
  auto it = first_.find(*key);
  if (it == first_.end()) return std::nullopt;
  return it->second;
}

void MapProvenance::write_csv(std::ostream& out, double resolution_m) const {
  std::vector<std::uint64_t> keys;
  keys.reserve(first_.size());
  for (const auto& [key, f] : first_) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  auto time = [&](double t) {
    if (!std::isnan(t)) out << t;
  };
  out << "x,y,z,first_peer_s,first_own_s\n";
  for (const std::uint64_t key : keys) {
    const Eigen::Vector3d c =
        (PeerHold::voxel_of(key).cast<double>() + Eigen::Vector3d::Constant(0.5)) * resolution_m;
    const First& f = first_.at(key);
    out << c.x() << ',' << c.y() << ',' << c.z() << ',';
    time(f.peer_s);
    out << ',';
    time(f.own_s);
    out << '\n';
  }
}

}  // namespace swarm::perception
