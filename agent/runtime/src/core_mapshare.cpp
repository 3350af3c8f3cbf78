// Collective perception in AgentCore: the own map changes out as one
// swarm/map_update per period, the peers' updates fused into the local map
// at a tick every agent agrees on (docs/architecture.md, "Collective
// perception").
//
// Lockstep rule: every agent with sharing on publishes on the same grid of
// simulated time (empty updates too), before its answer to that tick k, and
// fuses the peers' updates of tick k at tick k + fuse_delay_ticks, before
// the depth frame of that tick (so the own observation of that tick wins).
// That tick waits for the update of every peer live both at k and at the
// fusing tick, as it waits for their plans, so the fused map does not depend
// on which sample arrived first.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "swarm/perception/map_share.hpp"
#include "swarm/runtime/agent_core.hpp"

namespace swarm::agent {
namespace {

// The first few dropped updates are logged one by one, later ones only
// every kRepeatedDropEvery-th.
constexpr uint64_t kFirstDrops = 5;
constexpr uint64_t kRepeatedDropEvery = 100;

bool listed(const ClockTick& tick, uint16_t id) {
  return std::any_of(tick.live.begin(), tick.live.end(),
                     [id](const auto& entry) { return entry.first == id; });
}

}  // namespace

void AgentCore::accept_peer_map_update(mapshare::MapUpdate update) {
  if (!params_.map_share.enabled || update.uav_id == id_) return;
  auto seq = peer_map_seq_.find(update.uav_id);
  if (seq != peer_map_seq_.end() && update.seq <= seq->second) {
    ++counters_.map_updates_dropped;
    return;
  }
  peer_map_seq_[update.uav_id] = update.seq;
  peer_map_tick_[update.uav_id] = update.tick;
  pending_maps_.push_back(std::move(update));
}

bool AgentCore::peer_maps_ready(const ClockTick& tick) const {
  if (!params_.map_share.enabled || !map_publish_tick_) return true;
  const uint64_t fuse_tick =
      *map_publish_tick_ + static_cast<uint64_t>(params_.map_share.fuse_delay_ticks);
  if (tick.tick != fuse_tick) return true;
  for (const uint16_t peer : map_publish_live_) {
    if (!listed(tick, peer)) continue;
    auto it = peer_map_tick_.find(peer);
    if (it == peer_map_tick_.end() || it->second < *map_publish_tick_) return false;
  }
  return true;
}

std::size_t AgentCore::fuse_peer_maps(const ClockTick& tick) {
  if (!params_.map_share.enabled || pending_maps_.empty()) return 0;
  const uint64_t delay = static_cast<uint64_t>(params_.map_share.fuse_delay_ticks);
  // Lockstep: only updates whose fusing tick has come, in one order on
  // every agent; real time: all that arrived.
  auto due = [&](const mapshare::MapUpdate& u) {
    return !tick.lockstep || u.tick + delay <= tick.tick;
  };
  std::vector<mapshare::MapUpdate> now;
  std::vector<mapshare::MapUpdate> later;
  for (mapshare::MapUpdate& u : pending_maps_) (due(u) ? now : later).push_back(std::move(u));
  pending_maps_ = std::move(later);
  std::sort(now.begin(), now.end(), [](const auto& a, const auto& b) {
    return std::tie(a.tick, a.uav_id, a.seq) < std::tie(b.tick, b.uav_id, b.seq);
  });
  std::size_t changed = 0;
  auto drop = [&](const mapshare::MapUpdate& u, const std::string& why) {
    const uint64_t n = ++counters_.map_updates_dropped;
    if (n <= kFirstDrops || n % kRepeatedDropEvery == 0) {
      spdlog::warn("agent {}: tick {}: map update {} of UAV {} dropped: {}", id_, tick.tick, u.seq,
                   u.uav_id, why);
    }
  };
  for (const mapshare::MapUpdate& u : now) {
    if (std::abs(tick.sim_time - u.stamp_s) > params_.map_share.stale_after_s) {
      drop(u, "observed at " + std::to_string(u.stamp_s) + " s, " +
                  std::to_string(tick.sim_time - u.stamp_s) + " s from now (stale_after_s " +
                  std::to_string(params_.map_share.stale_after_s) + ")");
      continue;
    }
    const perception::FuseStats stats = perception::fuse_update(local_map_, u);
    if (!stats.ok) {
      drop(u, stats.error);
      continue;
    }
    ++counters_.map_updates_fused;
    counters_.map_voxels_fused += stats.changed;
    counters_.map_voxels_held += stats.held;
    changed += stats.changed;
  }
  return changed;
}

void AgentCore::record_map_provenance() {
  if (!params_.map_share.enabled) return;
  provenance_on_ = true;
  local_map_.set_occupied_log(true);
}

void AgentCore::note_map_provenance(double t_s) {
  if (!provenance_on_) return;
  std::vector<perception::OccupiedEvent>& log = local_map_.occupied_log();
  provenance_.note(log, t_s);
  log.clear();
}

std::optional<mapshare::MapUpdate> AgentCore::share_own_map(const ClockTick& tick) {
  if (!params_.map_share.enabled || !map_grid_.due(tick.sim_time)) return std::nullopt;
  mapshare::MapUpdate u = perception::take_own_changes(
      local_map_, static_cast<std::size_t>(params_.map_share.max_bytes));
  u.uav_id = id_;
  u.seq = ++map_seq_;
  u.tick = tick.lockstep ? tick.tick : 0;
  // Before the first frame the update is empty; its stamp is the tick's.
  u.stamp_s = counters_.depth_frames > 0 ? map_stamp_ : tick.sim_time;
  u.camera_position = map_camera_position_;
  u.camera_orientation = map_camera_orientation_;
  map_publish_tick_ = tick.tick;
  map_publish_live_.clear();
  for (const auto& [peer, seq] : tick.live) {
    if (peer != id_) map_publish_live_.push_back(peer);
  }
  ++counters_.map_updates_sent;
  counters_.map_bytes_sent += u.encoded_bytes();
  return u;
}

}  // namespace swarm::agent
