// The swarm/map_update decoder (common/mapshare decode): the input's first
// bytes fill the box and the two counts, the rest is split into the two run
// streams. decode must return; a refusal names its reason; an accepted
// update lists strictly increasing voxels inside the box, as many as the
// counts say, none in both streams.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fuzz_support.hpp"
#include "swarm/mapshare/map_update.hpp"

namespace {

using swarm::fuzz::require;
using swarm::fuzz::take;

void strictly_increasing_below(const std::vector<std::uint32_t>& v, std::uint64_t count) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    require(v[i] < count, "voxel inside the box");
    require(i == 0 || v[i] > v[i - 1], "voxels strictly increasing");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  swarm::mapshare::MapUpdate u;
  // Sizes as on the wire (uint16) so that boxes above the limit occur too.
  u.box.size = Eigen::Vector3i(take<uint16_t>(data, size), take<uint16_t>(data, size),
                               take<uint16_t>(data, size));
  u.occupied_voxels = take<uint16_t>(data, size);
  u.free_voxels = take<uint16_t>(data, size);
  const uint8_t split_byte = take<uint8_t>(data, size);
  const std::size_t split = split_byte % (size + 1);
  u.occupied_runs.assign(data, data + split);
  u.free_runs.assign(data + split, data + size);
  swarm::mapshare::DecodedUpdate out;
  const auto reason = swarm::mapshare::decode(u, out);
  if (reason) {
    require(!reason->empty(), "a refusal names its reason");
    return 0;
  }
  const std::uint64_t count = u.box.voxel_count();
  require(count <= swarm::mapshare::kMaxBoxVoxels, "box within the limit");
  require(out.occupied.size() == u.occupied_voxels, "occupied count");
  require(out.free.size() == u.free_voxels, "free count");
  strictly_increasing_below(out.occupied, count);
  strictly_increasing_below(out.free, count);
  return 0;
}
