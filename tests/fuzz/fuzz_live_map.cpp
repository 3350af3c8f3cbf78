// The ground station's live explored map (groundstation_core
// LiveExploredMap::fuse): the input is cut into updates of 19 header bytes
// (uav id, seq, stamp step, resolution choice, box origin and size, the two
// counts, the stream split) and the bytes up to the next header as run
// streams, fused in order into one map of UAVs 1-3 with a small leaf bound.
// fuse must return; a refusal names its reason; every update is fused or
// refused, exactly once; the map never holds more leaves than its bound;
// the merged map can always be built.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fuzz_support.hpp"
#include "swarm/groundstation/live_explored_map.hpp"

namespace {

using swarm::fuzz::require;
using swarm::fuzz::take;

// Voxel edges the agents use and some they do not (a leaf is 0.4 m).
constexpr double kResolutions[] = {0.1, 0.2, 0.4, 0.1333, 0.05, 0.8, 0.0, -0.1};
constexpr std::size_t kStreamBytes = 64;  // bytes of run streams per update
constexpr int kMaxLeaves = 4096;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  swarm::groundstation::LiveMapParams params;
  params.max_leaves = kMaxLeaves;
  swarm::groundstation::LiveExploredMap map({1, 2, 3}, swarm::exploredmap::ExploredMapParams{},
                                            params);
  double stamp = 0.0;
  std::uint64_t updates = 0;
  while (size > 0) {
    swarm::mapshare::MapUpdate u;
    u.uav_id = take<uint8_t>(data, size) % 5;
    u.seq = take<uint8_t>(data, size);
    stamp += static_cast<int8_t>(take<uint8_t>(data, size)) * 0.1;  // may go back
    u.stamp_s = stamp;
    u.resolution_m = kResolutions[take<uint8_t>(data, size) % std::size(kResolutions)];
    // One field after the other (argument evaluation order is unspecified).
    for (int a = 0; a < 3; ++a) u.box.origin[a] = take<int16_t>(data, size);
    // Far boxes too: beyond the area bound and the OctoMap key range.
    if (take<uint8_t>(data, size) % 2 != 0) u.box.origin *= 4096;
    for (int a = 0; a < 3; ++a) u.box.size[a] = take<uint8_t>(data, size);
    u.occupied_voxels = take<uint16_t>(data, size);
    u.free_voxels = take<uint16_t>(data, size);
    const std::size_t split = take<uint8_t>(data, size);
    const std::size_t n = size < kStreamBytes ? size : kStreamBytes;
    const std::size_t cut = split % (n + 1);
    u.occupied_runs.assign(data, data + cut);
    u.free_runs.assign(data + cut, data + n);
    data += n;
    size -= n;
    const swarm::groundstation::FuseResult r = map.fuse(u);
    ++updates;
    if (r.rejected) require(!r.reason.empty(), "a refusal names its reason");
    require(map.stats().updates_fused + map.stats().rejected_total() == updates,
            "every update fused or refused once");
    require(map.leaf_count() <= static_cast<std::size_t>(kMaxLeaves), "leaves within the bound");
  }
  require(map.merged() != nullptr, "the merged map is built");
  return 0;
}
