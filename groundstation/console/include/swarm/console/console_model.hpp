// What the console shows beyond the monitor's snapshot: each UAV's heading
// and trail, the mission's home, POIs (with status) and tour, the formation
// lines and an event log. It observes the same samples as the monitor's view
// (monitor::SampleObserver) and renders the page's JSON state
// ("swarm-console/1", docs/console.md). Times are passed in; nothing here
// reads a clock, so the model is deterministic under test.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "swarm/console/explored_layer.hpp"
#include "swarm/console/link_quality.hpp"
#include "swarm/console/params.hpp"
#include "swarm/console/prize_book.hpp"
#include "swarm/monitor/mission_progress.hpp"
#include "swarm/monitor/observer.hpp"
#include "swarm/monitor/snapshot.hpp"
#include "swarm/world/world_spec.hpp"

namespace swarm::console {

// Identifies the JSON layout; bumped when a field changes meaning.
inline constexpr const char* kStateSchema = "swarm-console/1";

struct ConsoleEvent {
  uint64_t seq = 0;                // 1, 2, ... in the order logged
  double console_time_s = 0.0;     // s, console clock
  std::optional<double> sim_time;  // s, when the source says
  std::string kind;  // "state", "central", "lost", "live", "mission", "command", "poi", sim event
                     // names ("collision_obstacle", ...), "console"
  std::optional<uint16_t> uav_id;
  std::string text;
};

// Yaw (rad, ENU, from +x towards +y) of a body-to-world rotation.
double yaw_of(const Eigen::Quaterniond& q);

// "pending", "reached_in_window", "reached_late" (outside the window),
// "missed" (passed, or its window closed, without an arrival seen);
// `mission_time`: s since EXECUTE took effect, nullopt before.
std::string poi_status(const monitor::PoiStatus& poi, std::optional<double> mission_time);

class ConsoleModel : public monitor::SampleObserver {
 public:
  explicit ConsoleModel(const ConsoleParams& params);

  void on_heartbeat(const monitor::HeartbeatInput& hb, double now_s) override;
  void on_odometry(const Odometry& odom, double now_s) override;
  void on_mission(const MissionPlan& mission) override;
  void on_command(const monitor::CommandInput& command) override;
  void on_sim_event(const SimEvent& event) override;
  // Fused into the explored layer, when there is one; the first refused
  // updates go into the event log with the reason, later ones are counted.
  void on_map_update(const mapshare::MapUpdate& update, double now_s) override;
  // The obstacles of a world file, shown as such (the simulation's world,
  // not what the swarm has seen); sent in the full state only, as they do
  // not change.
  void set_world(const world::WorldSpec& world, const std::string& label);
  // What the swarm has seen (explored_layer.hpp), drawn apart from the
  // world file; without one the state's "explored" is null.
  void set_explored(ExploredLayer layer) { explored_.emplace(std::move(layer)); }
  const std::optional<ExploredLayer>& explored() const { return explored_; }
  // Where the prizes of an observed mission come from (prize_book.hpp);
  // without one the state's prize is unknown.
  void set_prize_book(PrizeBook book) { prize_book_ = std::move(book); }
  // A line from the console itself (a command it sent and its result).
  void note(const std::string& text, double now_s);

  // Once per push, after the samples: logs what only a comparison of two
  // snapshots shows (a UAV lost or back, a POI reached) and renders the state.
  // `full` holds every UAV's whole trail; the delta only the trail points
  // added since the previous call (and the events since then), so that a
  // page that holds the previous state can append them.
  struct Rendered {
    nlohmann::json full;
    nlohmann::json delta;
  };
  Rendered update(const monitor::Snapshot& snap, const std::optional<MissionPlan>& mission,
                  const monitor::MissionProgress& progress);

  const std::deque<ConsoleEvent>& events() const { return events_; }

 private:
  struct Track {
    std::optional<double> heading;
    std::deque<Eigen::Vector3d> trail;
    uint64_t trail_total = 0;  // points ever added (the index after the newest)
    uint64_t trail_sent = 0;   // trail_total at the previous update
    std::string state;
    bool central = false;
    std::optional<std::string> status;  // monitor status at the previous update
    std::optional<LinkQuality> link;    // from the first heartbeat on
  };

  void log(double now_s, std::optional<double> sim_time, std::string kind,
           std::optional<uint16_t> uav, std::string text);
  nlohmann::json mission_json(const monitor::Snapshot& snap,
                              const std::optional<MissionPlan>& mission,
                              const monitor::MissionProgress& progress) const;
  nlohmann::json uav_json(const monitor::UavSnapshot& u, const Track* track, bool full,
                          double now_s) const;

  ConsoleParams params_;
  std::map<uint16_t, Track> tracks_;
  std::deque<ConsoleEvent> events_;
  uint64_t event_seq_ = 0;
  uint64_t events_sent_ = 0;  // seq of the newest event in the previous update
  double last_now_s_ = 0.0;
  std::map<uint32_t, bool> poi_arrived_;  // POI id -> arrival logged
  std::optional<uint32_t> mission_id_;
  nlohmann::json world_ = nullptr;
  std::optional<ExploredLayer> explored_;
  std::optional<PrizeBook> prize_book_;
};

}  // namespace swarm::console
