#include "swarm/common/sim_event.hpp"

#include <array>
#include <utility>

namespace swarm {
namespace {

constexpr std::array<std::pair<SimEventKind, const char*>, 8> kNames{{
    {SimEventKind::kCollisionObstacle, "collision_obstacle"},
    {SimEventKind::kCollisionUav, "collision_uav"},
    {SimEventKind::kCollisionGround, "collision_ground"},
    {SimEventKind::kSpawned, "spawned"},
    {SimEventKind::kLanded, "landed"},
    {SimEventKind::kFailed, "failed"},
    {SimEventKind::kCrashed, "crashed"},
    {SimEventKind::kSimEnd, "sim_end"},
}};

}  // namespace

const char* event_name(SimEventKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

std::optional<SimEventKind> sim_event_kind(std::string_view name) {
  for (const auto& [k, n] : kNames) {
    if (name == n) return k;
  }
  return std::nullopt;
}

bool is_collision(SimEventKind kind) {
  return kind == SimEventKind::kCollisionObstacle || kind == SimEventKind::kCollisionUav ||
         kind == SimEventKind::kCollisionGround;
}

}  // namespace swarm
