// The page's layer of what the swarm has seen: the agents' swarm/map_update
// samples fused into the ground station's LiveExploredMap (the same checks,
// counts and leaf rule as `groundstation --explored-map`), projected to 2-D
// columns at the map's leaf edge and sent to the page as diffs.
//
// Column (ix, iy) covers x in [ix, ix + 1) and y in [iy, iy + 1) times the
// leaf edge. It is drawn when a leaf above it whose centre lies in
// [min_z_m, max_z_m] is occupied in the merged map; its band is the lowest
// and highest such leaf layer (layer kz covers z in [kz, kz + 1) times the
// leaf edge). The page holds the drawn columns: the full state carries all
// of them, a delta the columns set (added, or their band changed) and
// cleared since the previous push, at most max_cells_per_push, so that a
// map that grows by thousands of columns at once reaches the page over
// several pushes instead of in one long message. Times are passed in.
#pragma once

#include <Eigen/Core>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "swarm/console/params.hpp"
#include "swarm/exploredmap/explored_map.hpp"
#include "swarm/groundstation/live_explored_map.hpp"
#include "swarm/mapshare/map_update.hpp"

namespace swarm::console {

// What the page calls the layer: the agents' own depth, as it arrives; not
// the simulator's world file.
inline constexpr const char* kExploredLabel = "explored by the swarm (agents' depth, live)";

struct ColumnKey {
  std::int32_t ix = 0;
  std::int32_t iy = 0;
  auto operator<=>(const ColumnKey&) const = default;
};
struct Band {
  std::int32_t lo = 0;  // lowest occupied leaf layer drawn
  std::int32_t hi = 0;  // highest
  bool operator==(const Band&) const = default;
};
using Columns = std::map<ColumnKey, Band>;

// The columns of `occupied_leaves` (leaf indices, LiveExploredMap::
// occupied_leaves) whose leaf centre, (kz + 0.5) * leaf_m, lies in
// [min_z_m, max_z_m].
Columns project_columns(const std::vector<Eigen::Vector3i>& occupied_leaves, double leaf_m,
                        double min_z_m, double max_z_m);

// The first `max_changes` differences from `from` to `to` in ascending
// column order: columns of `to` that `from` lacks or holds with another band
// (set), columns of `from` that `to` lacks (clear); `pending` counts the
// differences left out.
struct ColumnDiff {
  std::vector<std::pair<ColumnKey, Band>> set;
  std::vector<ColumnKey> clear;
  std::size_t pending = 0;
};
ColumnDiff diff_columns(const Columns& from, const Columns& to, std::size_t max_changes);
void apply_diff(Columns& columns, const ColumnDiff& diff);

class ExploredLayer {
 public:
  // `uav_ids`, `map`, `live`: what LiveExploredMap takes (the mission's UAVs,
  // the agents' explored-map leaf edge, the live map's bounds); throws
  // ConfigError on invalid ones. `note`, when not empty, goes to the page
  // with the layer (e.g. that the scenario's agents share no map).
  ExploredLayer(const ExploredLayerParams& params, std::set<std::uint16_t> uav_ids,
                const exploredmap::ExploredMapParams& map, const groundstation::LiveMapParams& live,
                std::string note = "");

  // Checks and fuses one update (LiveExploredMap::fuse); never throws on
  // its content.
  groundstation::FuseResult fuse(const mapshare::MapUpdate& update);

  // Once per push at console time `now_s`: projects the live map again when
  // period_s has passed since the previous projection and an update was
  // fused since, then moves up to max_cells_per_push differences between
  // the drawn columns and the projection into the drawn ones. `full`: the
  // layer with every drawn column; `delta`: the columns set and cleared by
  // this call. Both carry the counts (drawn, pending, not drawn, updates
  // fused and refused, leaves held).
  struct Rendered {
    nlohmann::json full;
    nlohmann::json delta;
  };
  Rendered update(double now_s);

  const Columns& drawn() const { return drawn_; }
  const groundstation::LiveExploredMap& map() const { return map_; }
  double leaf_m() const { return leaf_m_; }

 private:
  void project();
  nlohmann::json counts() const;

  ExploredLayerParams params_;
  double leaf_m_;
  groundstation::LiveExploredMap map_;
  std::string note_;
  Columns target_;             // the newest projection, cut to max_cells
  Columns drawn_;              // what the page holds after the newest update
  std::size_t not_drawn_ = 0;  // projected columns beyond max_cells
  std::size_t pending_ = 0;    // differences between drawn_ and target_ not sent yet
  std::optional<double> last_projection_s_;
  std::uint64_t fused_at_projection_ = 0;  // updates fused at the newest projection
  nlohmann::json cells_;  // drawn_ as the full state's flat list, rebuilt when it changes
  bool cells_stale_ = true;
};

}  // namespace swarm::console
