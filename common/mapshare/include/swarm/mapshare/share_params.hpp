// Parameters of collective perception: how often and how large an agent's
// swarm/map_update is, and how a receiver fuses its peers' updates (the
// scenario's `agent.map_share` section).
#pragma once

#include <cstddef>

#include "swarm/common/config.hpp"

namespace swarm::mapshare {

// The wire bound of one update's run streams (idl/common.idl MAX_MAP_UPDATE_BYTES).
inline constexpr std::size_t kMaxUpdateBytes = 16384;

struct MapShareParams {
  // Publish own map changes and fuse the peers'. Off keeps every agent's map
  // its own camera's only, exactly as without this feature.
  bool enabled = false;
  // s (simulated): one update per period, on the period grid of simulation
  // time. 0.5 s is 1 m of flight at the paper's 2 m/s cruise, a tenth of the
  // camera's 5 m range: a peer learns a voxel well before it can reach it.
  double period_s = 0.5;
  // bytes: run-stream budget of one update (occupied voxels first; what
  // does not fit waits for the next update). Bounds the rate per UAV at
  // max_bytes / period_s.
  int max_bytes = 8192;
  // Lockstep ticks between an update's tick and the tick that fuses it;
  // every agent fuses the same updates at the same tick.
  int fuse_delay_ticks = 1;
  // s (simulated): an update whose observation is older than this when it
  // would be fused is dropped (a link that lagged this long carries space
  // the receiver's window has left or its own camera covers).
  double stale_after_s = 2.0;
  // m: a peer's voxel outside the receiver's window is kept while it lies
  // within this distance of the window centre, and fused when the window
  // reaches it (a neighbour's update covers the neighbour's window, most of
  // it beyond the receiver's: 10 m window + 3-6 m formation spacing). 0
  // drops them, as the window forgets what it leaves.
  double hold_radius_m = 15.0;
  // Most peer voxels held at once per agent (about 40 bytes each with the
  // hash table: 10 MB); new ones are refused beyond it.
  int max_held_voxels = 262144;

  void load(const ConfigNode& node);
};

}  // namespace swarm::mapshare
