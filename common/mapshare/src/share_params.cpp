#include "swarm/mapshare/share_params.hpp"

namespace swarm::mapshare {

void MapShareParams::load(const ConfigNode& node) {
  node.read("enabled", enabled);
  node.read("period_s", period_s, Bounds<double>{0.01, 10.0});
  node.read("max_bytes", max_bytes, Bounds<int>{64, static_cast<int>(kMaxUpdateBytes)});
  node.read("fuse_delay_ticks", fuse_delay_ticks, Bounds<int>{1, 1000});
  node.read("stale_after_s", stale_after_s, Bounds<double>{0.01, 600.0});
  node.read("hold_radius_m", hold_radius_m, Bounds<double>{0.0, 1000.0});
  node.read("max_held_voxels", max_held_voxels, Bounds<int>{0, 1 << 26});
  node.reject_unknown_keys();
}

}  // namespace swarm::mapshare
