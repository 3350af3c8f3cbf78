#include "swarm/console/prize_book.hpp"

#include <cmath>

namespace swarm::console {

std::variant<std::map<uint32_t, double>, std::string> mission_prizes(const MissionPlan& mission,
                                                                     const PrizeBook& book) {
  std::map<uint32_t, double> prizes;
  for (const MissionWaypoint& w : mission.waypoints) {
    if (w.poi_id == 0) continue;  // home
    const groundstation::Poi* match = nullptr;
    for (const groundstation::Poi& p : book.pois) {
      if (p.id == w.poi_id) match = &p;
    }
    const std::string poi =
        "POI " + std::to_string(w.poi_id) + " of mission " + std::to_string(mission.mission_id);
    if (!match) return poi + " is not in " + book.source;
    if ((match->position - w.position).norm() > kPrizePoiTolerance) {
      return poi + " lies elsewhere than in " + book.source;
    }
    if (std::abs(match->window_open_s - w.window_open) > kPrizePoiTolerance ||
        std::abs(match->window_close_s - w.window_close) > kPrizePoiTolerance ||
        std::abs(match->service_s - w.service_time) > kPrizePoiTolerance) {
      return poi + " has another window or service time than in " + book.source;
    }
    prizes[w.poi_id] = match->prize;
  }
  return prizes;
}

}  // namespace swarm::console
