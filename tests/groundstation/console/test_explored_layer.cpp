// The console's explored layer: the live map's occupied leaves projected to
// columns (ground band left out), bounded diffs that a page applying them
// ends up with exactly the full state's columns, the projection period, the
// cap on drawn columns, and refused updates counted and logged.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <set>

#include "swarm/console/console_model.hpp"
#include "swarm/console/explored_layer.hpp"
#include "swarm/mapshare/share_params.hpp"
#include "swarm/testing/map_updates.hpp"

namespace swarm::console {
namespace {

constexpr double kVoxel_m = 0.1;  // the agents' local map
constexpr double kLeaf_m = 0.4;   // ExploredMapParams' default leaf edge

Eigen::Vector3i leaf(int x, int y, int z) { return {x, y, z}; }

// An update of `uav` holding `occupied` and `free` voxels (global indices
// of the 0.1 m grid) in a box around all of them.
mapshare::MapUpdate make_update(std::uint16_t uav, std::uint32_t seq, double stamp,
                                const std::vector<Eigen::Vector3i>& occupied,
                                const std::vector<Eigen::Vector3i>& free = {}) {
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(1 << 20), hi = -lo;
  for (const auto* list : {&occupied, &free}) {
    for (const Eigen::Vector3i& g : *list) {
      lo = lo.cwiseMin(g);
      hi = hi.cwiseMax(g);
    }
  }
  const mapshare::VoxelBox box{lo, (hi - lo).array() + 1};
  return testing::encode_update(uav, seq, stamp, box, kVoxel_m, occupied, free);
}

// The surface voxels of a vertical trunk (a square ring of 0.1 m voxels
// around voxel column (cx, cy), half width `half` voxels) from voxel layer
// z0 to z1, and the ground voxels (layer -1, just below z = 0) around it.
std::vector<Eigen::Vector3i> trunk(int cx, int cy, int half, int z0, int z1) {
  std::vector<Eigen::Vector3i> out;
  for (int z = z0; z <= z1; ++z) {
    for (int x = cx - half; x <= cx + half; ++x) {
      for (int y = cy - half; y <= cy + half; ++y) {
        if (std::abs(x - cx) == half || std::abs(y - cy) == half) out.emplace_back(x, y, z);
      }
    }
  }
  return out;
}

std::vector<Eigen::Vector3i> ground(int x0, int x1, int y0, int y1) {
  std::vector<Eigen::Vector3i> out;
  for (int x = x0; x <= x1; ++x) {
    for (int y = y0; y <= y1; ++y) out.emplace_back(x, y, -1);
  }
  return out;
}

ExploredLayer layer(ExploredLayerParams p = {}) {
  return ExploredLayer(p, {1, 2}, exploredmap::ExploredMapParams{}, groundstation::LiveMapParams{});
}

// What a page holds after applying the layer's messages (console.js
// mergeExplored): the full state's columns, then each delta's clears and sets.
struct Page {
  std::map<std::pair<int, int>, std::pair<int, int>> cells;
  void full(const nlohmann::json& e) {
    cells.clear();
    const auto& c = e.at("cells");
    for (size_t i = 0; i + 3 < c.size(); i += 4) cells[{c[i], c[i + 1]}] = {c[i + 2], c[i + 3]};
  }
  void delta(const nlohmann::json& e) {
    const auto& clear = e.at("clear");
    for (size_t i = 0; i + 1 < clear.size(); i += 2) cells.erase({clear[i], clear[i + 1]});
    const auto& set = e.at("set");
    for (size_t i = 0; i + 3 < set.size(); i += 4) {
      cells[{set[i], set[i + 1]}] = {set[i + 2], set[i + 3]};
    }
  }
};

Page page_of_full(const nlohmann::json& e) {
  Page p;
  p.full(e);
  return p;
}

TEST(ExploredLayer, ProjectionKeepsLeavesWhoseCentreLiesInTheBand) {
  // Leaf layer kz has its centre at (kz + 0.5) * 0.4 m: -0.2, 0.2, 0.6, 1.0, ...
  const std::vector<Eigen::Vector3i> leaves = {
      leaf(3, 4, -1), leaf(3, 4, 0),                   // ground layers only: not drawn
      leaf(5, -2, 0), leaf(5, -2, 1), leaf(5, -2, 6),  // band 1..6 (0.6 m to 2.6 m)
      leaf(-7, 0, 3),                                  // one leaf at 1.4 m
      leaf(0, 0, 30)};                                 // 12.2 m, above max_z_m below
  const Columns c = project_columns(leaves, kLeaf_m, 0.5, 10.0);
  const Columns expected = {{{5, -2}, {1, 6}}, {{-7, 0}, {3, 3}}};
  EXPECT_EQ(c, expected);
  // A centre exactly on a bound is inside (0.5 m leaves: layer 1's centre
  // is 0.75 m, exact in binary).
  EXPECT_EQ(project_columns({leaf(1, 1, 1)}, 0.5, 0.75, 0.75).size(), 1u);
  EXPECT_TRUE(project_columns({leaf(1, 1, 1)}, 0.5, 0.76, 10.0).empty());
  EXPECT_TRUE(project_columns({leaf(1, 1, 1)}, 0.5, 0.0, 0.74).empty());
}

TEST(ExploredLayer, BoundedDiffsClearFirstAndConverge) {
  const Columns from = {{{0, 0}, {1, 2}}, {{1, 0}, {1, 1}}, {{2, 0}, {1, 5}}, {{3, 3}, {2, 2}}};
  const Columns to = {{{1, 0}, {1, 1}},   // unchanged
                      {{2, 0}, {1, 6}},   // band grew
                      {{4, 0}, {1, 1}},   // new
                      {{5, 0}, {1, 1}}};  // new
  const ColumnDiff all = diff_columns(from, to, 100);
  EXPECT_EQ(all.clear, (std::vector<ColumnKey>{{0, 0}, {3, 3}}));
  ASSERT_EQ(all.set.size(), 3u);
  EXPECT_EQ(all.set[0].first, (ColumnKey{2, 0}));
  EXPECT_EQ(all.set[0].second, (Band{1, 6}));
  EXPECT_EQ(all.pending, 0u);
  // Two at a time: the clears, then the sets.
  Columns drawn = from;
  ColumnDiff d = diff_columns(drawn, to, 2);
  EXPECT_EQ(d.clear.size(), 2u);
  EXPECT_TRUE(d.set.empty());
  EXPECT_EQ(d.pending, 3u);
  apply_diff(drawn, d);
  d = diff_columns(drawn, to, 2);
  EXPECT_EQ(d.set.size(), 2u);
  EXPECT_EQ(d.pending, 1u);
  apply_diff(drawn, d);
  d = diff_columns(drawn, to, 2);
  EXPECT_EQ(d.set.size(), 1u);
  EXPECT_EQ(d.pending, 0u);
  apply_diff(drawn, d);
  EXPECT_EQ(drawn, to);
  EXPECT_TRUE(diff_columns(drawn, to, 2).set.empty());
}

TEST(ExploredLayer, RandomDiffsReachTheTargetWithinTheBoundAndNeverOvershoot) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-6, 6), band(0, 3);
  auto random_columns = [&] {
    Columns c;
    for (int k = 0; k < 60; ++k) c[{coord(rng), coord(rng)}] = Band{1, 1 + band(rng)};
    return c;
  };
  for (int round = 0; round < 50; ++round) {
    Columns drawn = random_columns();
    const Columns to = random_columns();
    const size_t budget = 1 + round % 7;
    const size_t total = diff_columns(drawn, to, SIZE_MAX).set.size() +
                         diff_columns(drawn, to, SIZE_MAX).clear.size();
    const size_t cap = std::max(drawn.size(), to.size());
    size_t steps = 0;
    for (;;) {
      const ColumnDiff d = diff_columns(drawn, to, budget);
      if (d.set.empty() && d.clear.empty()) break;
      EXPECT_LE(d.set.size() + d.clear.size(), budget);
      apply_diff(drawn, d);
      EXPECT_LE(drawn.size(), cap);
      ++steps;
    }
    EXPECT_EQ(drawn, to);
    EXPECT_EQ(steps, (total + budget - 1) / budget) << "budget " << budget;
  }
}

TEST(ExploredLayer, FusedTrunkIsDrawnWithoutTheGroundAndDeltasRebuildTheFullState) {
  ExploredLayer l = layer();
  // A trunk of 0.5 m x 0.5 m (voxels 18..22 around 20, x 1.8-2.3 m) from
  // 0 to 3 m, seen by UAV 1 over the ground around it.
  ASSERT_FALSE(
      l.fuse(make_update(1, 1, 1.0, trunk(20, 30, 2, 0, 29), ground(10, 30, 20, 40))).rejected);
  const auto r = l.update(0.0);
  const Page page = page_of_full(r.full);
  // Voxel x 18..22 lies in leaves 4 and 5 (1.6-2.0, 2.0-2.4 m), y 28..32 in
  // leaves 7 and 8; z 0..29 in leaf layers 0..7, layer 0 (centre 0.2 m)
  // below min_z_m.
  std::map<std::pair<int, int>, std::pair<int, int>> expected;
  for (int x : {4, 5})
    for (int y : {7, 8}) expected[{x, y}] = {1, 7};
  EXPECT_EQ(page.cells, expected);
  EXPECT_EQ(r.full["count"], 4);
  EXPECT_EQ(r.full["label"], kExploredLabel);
  EXPECT_DOUBLE_EQ(r.full["leaf_m"].get<double>(), kLeaf_m);
  EXPECT_EQ(r.full["updates_fused"], 1);
  // The first push's delta carries the same columns.
  Page from_deltas;
  from_deltas.delta(r.delta);
  EXPECT_EQ(from_deltas.cells, expected);
  // Nothing new: an empty delta.
  const auto again = l.update(0.1);
  EXPECT_TRUE(again.delta["set"].empty() && again.delta["clear"].empty());
  EXPECT_EQ(page_of_full(again.full).cells, expected);
}

TEST(ExploredLayer, ProjectsOncePerPeriodAndClearsWhatTurnedFree) {
  ExploredLayerParams p;
  p.period_s = 1.0;
  ExploredLayer l = layer(p);
  ASSERT_FALSE(l.fuse(make_update(1, 1, 1.0, trunk(20, 30, 2, 5, 9))).rejected);
  EXPECT_EQ(l.update(0.0).full["count"], 4);
  // A second trunk, fused 0.3 s later: drawn only once the period is over.
  ASSERT_FALSE(l.fuse(make_update(2, 1, 1.3, trunk(60, 30, 1, 5, 9))).rejected);
  EXPECT_EQ(l.update(0.3).full["count"], 4);
  EXPECT_EQ(l.update(0.9).full["count"], 4);
  const auto r = l.update(1.0);
  // Voxels x 59..61 lie in leaves 14 (56-59) and 15 (60-63), y 29..31 in 7.
  EXPECT_EQ(r.full["count"], 6);
  EXPECT_EQ(r.delta["set"], nlohmann::json::array({14, 7, 1, 2, 15, 7, 1, 2}));
  // UAV 1 sees its trunk free now: its columns are cleared.
  std::vector<Eigen::Vector3i> none;
  ASSERT_FALSE(l.fuse(make_update(1, 2, 2.0, none, trunk(20, 30, 2, 5, 9))).rejected);
  const auto cleared = l.update(2.0);
  EXPECT_EQ(cleared.delta["clear"].size(), 8u);  // four columns, two numbers each
  Page page = page_of_full(r.full);
  page.delta(cleared.delta);
  EXPECT_EQ(page.cells, page_of_full(cleared.full).cells);
  EXPECT_EQ(cleared.full["count"], 2);
}

TEST(ExploredLayer, ABigChangeReachesThePageOverSeveralPushes) {
  ExploredLayerParams p;
  p.max_cells_per_push = 3;
  ExploredLayer l = layer(p);
  // Ten trunks 1 m apart: ten columns (each 0.1 m trunk inside one leaf).
  std::vector<Eigen::Vector3i> voxels;
  for (int k = 0; k < 10; ++k) voxels.emplace_back(10 * k + 1, 1, 10);
  ASSERT_FALSE(l.fuse(make_update(1, 1, 1.0, voxels)).rejected);
  Page page;
  std::vector<int> counts, pending;
  for (int push = 0; push < 5; ++push) {
    const auto r = l.update(0.1 * push);
    if (push == 0) {
      page.full(r.full);
    } else {
      page.delta(r.delta);
    }
    EXPECT_LE(r.delta["set"].size() / 4 + r.delta["clear"].size() / 2, 3u);
    EXPECT_EQ(page.cells, page_of_full(r.full).cells) << "push " << push;
    counts.push_back(r.full["count"]);
    pending.push_back(r.full["pending"]);
  }
  EXPECT_EQ(counts, (std::vector<int>{3, 6, 9, 10, 10}));
  EXPECT_EQ(pending, (std::vector<int>{7, 4, 1, 0, 0}));
}

TEST(ExploredLayer, BeyondMaxCellsTheDrawnColumnsStayAndTheRestIsCounted) {
  ExploredLayerParams p;
  p.max_cells = 4;
  ExploredLayer l = layer(p);
  std::vector<Eigen::Vector3i> first;
  for (int k = 5; k < 8; ++k) first.emplace_back(10 * k + 1, 1, 10);  // columns x 12, 15, 17
  ASSERT_FALSE(l.fuse(make_update(1, 1, 1.0, first)).rejected);
  EXPECT_EQ(l.update(0.0).full["count"], 3);
  // Five more, two of them at lower x (sorted first): only one fits.
  std::vector<Eigen::Vector3i> more;
  for (int k : {0, 1, 8, 9, 10}) more.emplace_back(10 * k + 1, 1, 10);
  ASSERT_FALSE(l.fuse(make_update(2, 1, 1.0, more)).rejected);
  const auto r = l.update(1.0);
  EXPECT_EQ(r.full["count"], 4);
  EXPECT_EQ(r.full["not_drawn"], 4);
  const Page page = page_of_full(r.full);
  for (int x : {12, 15, 17}) EXPECT_TRUE(page.cells.count({x, 0})) << x;  // kept
  EXPECT_TRUE(page.cells.count({0, 0}));  // the lowest new one fills the rest
}

TEST(ExploredLayer, RefusedUpdatesAreCountedAndTheFirstOnesLogged) {
  ConsoleParams params;
  ConsoleModel model(params);
  model.set_explored(layer());
  mapshare::MapUpdate stranger = make_update(9, 1, 1.0, trunk(20, 30, 2, 5, 9));
  for (int k = 0; k < 8; ++k) {
    stranger.seq = static_cast<std::uint32_t>(k + 1);
    model.on_map_update(stranger, 0.5);
  }
  mapshare::MapUpdate bad_edge = make_update(1, 1, 1.0, trunk(20, 30, 2, 5, 9));
  bad_edge.resolution_m = 0.3;
  model.on_map_update(bad_edge, 0.6);
  monitor::MissionProgress progress(1.0);
  monitor::Snapshot snap;
  snap.monitor_time_s = 1.0;
  const auto r = model.update(snap, std::nullopt, progress);
  EXPECT_EQ(r.full["explored"]["updates_rejected"], 9);
  EXPECT_EQ(r.full["explored"]["updates_fused"], 0);
  EXPECT_EQ(r.full["explored"]["count"], 0);
  int logged = 0;
  for (const ConsoleEvent& e : model.events()) {
    if (e.kind != "map") continue;
    ++logged;
    EXPECT_NE(e.text.find("of UAV 9: not a UAV of this mission refused (unknown uav)"),
              std::string::npos)
        << e.text;
  }
  EXPECT_EQ(logged, 5);
  // Without a layer the state's explored is null and updates are ignored.
  ConsoleModel bare(params);
  bare.on_map_update(stranger, 0.5);
  EXPECT_TRUE(bare.update(snap, std::nullopt, progress).full["explored"].is_null());
  EXPECT_TRUE(bare.events().empty());
}

TEST(ExploredLayer, InvalidParametersAreRefusedAtConstruction) {
  ExploredLayerParams p;
  p.min_z_m = 3.0;
  p.max_z_m = 2.0;
  EXPECT_THROW(layer(p), ConfigError);
  p = {};
  p.max_cells_per_push = 0;
  EXPECT_THROW(layer(p), ConfigError);
  exploredmap::ExploredMapParams leaf;
  leaf.resolution_m = -1.0;
  EXPECT_THROW(ExploredLayer(ExploredLayerParams{}, {1}, leaf, groundstation::LiveMapParams{}),
               ConfigError);
}

}  // namespace
}  // namespace swarm::console
