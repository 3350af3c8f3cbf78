#include "swarm/lockstep/writer_liveliness.hpp"

namespace swarm::simworld {

WriterLiveliness::WriterLiveliness(double silence_s) : silence_s_(silence_s) {}

WriterLiveliness::Seen WriterLiveliness::on_heartbeat(uint64_t writer, uint16_t uav, double wall) {
  auto it = writers_.find(writer);
  if (it != writers_.end() && it->second.uav == uav) {
    it->second.last_heartbeat_wall = wall;
    return Seen::kKnown;
  }
  bool had_writer = false;
  for (const auto& [handle, w] : writers_) {
    if (w.uav == uav && handle != writer) had_writer = true;
  }
  writers_[writer] = Writer{uav, true, wall};
  return had_writer ? Seen::kNewWriter : Seen::kFirstWriter;
}

void WriterLiveliness::on_report(uint64_t writer, std::optional<bool> alive, uint32_t alive_total) {
  alive_total_ = alive_total;
  auto it = writers_.find(writer);
  if (it == writers_.end() || !alive) return;
  it->second.named_alive = *alive;
}

uint32_t WriterLiveliness::unnamed_losses() const {
  if (!alive_total_) return 0;
  uint32_t named = 0;
  for (const auto& [handle, w] : writers_) named += w.named_alive ? 1 : 0;
  return named > *alive_total_ ? named - *alive_total_ : 0;
}

bool WriterLiveliness::alive(uint16_t uav, double wall) const {
  const bool unnamed = unnamed_losses() > 0;
  for (const auto& [handle, w] : writers_) {
    if (w.uav != uav || !w.named_alive) continue;
    if (unnamed && wall - w.last_heartbeat_wall > silence_s_) continue;
    return true;
  }
  return false;
}

std::set<uint16_t> WriterLiveliness::uavs() const {
  std::set<uint16_t> out;
  for (const auto& [handle, w] : writers_) out.insert(w.uav);
  return out;
}

}  // namespace swarm::simworld
