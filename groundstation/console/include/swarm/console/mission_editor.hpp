// The console's mission editing: the operator loads a POI file or edits the
// POIs on the map (add, move, delete, prize, window, required sensors) and
// the console plans the tour with the ground station's own route making
// (groundstation::make_route: the PC-TSP-TW planner, then the timing of the
// central reference). Every request is checked first; a refused one (bad
// JSON, a window that closes before it opens, a POI outside the mission
// area, a malformed file, a tour that cannot be flown) changes nothing, so
// the previous plan stays. Not thread-safe: the HTTP server calls it under
// one lock.
//
//   POST /api/pois/load  {"name": "pois.csv", "text": "..."}   (.csv or .yaml/.yml by name)
//   POST /api/plan       {"pois": [POI, ...]}                  (the whole edited set)
//   GET  /api/plan       the editor's state (state_json)
// POI: {"id": 3, "name": "triage", "position": [x, y, z], "prize": 20,
//       "window_open_s": 20, "window_close_s": 300, "service_s": 3,
//       "sensors": "thermal;gas"}   (name, service_s and sensors optional)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "mission_config.hpp"
#include "swarm/groundstation/poi.hpp"

namespace swarm::console {

// Longest body of a plan or load request, bytes (a POI is about 150).
inline constexpr size_t kMaxPlanBodyBytes = 1 << 20;

struct EditorAnswer {
  int http_status = 200;
  nlohmann::json body;  // {"ok": true, ...state} or {"ok": false, "error": REASON, "version": N}
};

class MissionEditor {
 public:
  // `mission`: the scenario's (load_mission_config, select_fleet), `home`:
  // the scenario's home, `arrival_radius_m`: the ground station's.
  MissionEditor(groundstation::MissionConfig mission, const Eigen::Vector3d& home,
                double arrival_radius_m);

  // Plans the scenario's POI file (mission.poi_file), when it names one.
  // The answer says why not when it cannot be planned.
  EditorAnswer plan_scenario_file();
  EditorAnswer load_file(std::string_view body);
  EditorAnswer plan(std::string_view body);

  // {"version": N (0 before the first plan; +1 per accepted request),
  //  "source", "home", "area" ({"min", "max"} or null), "start_time_s",
  //  "pois": [POI, ...], "plan": {...} or null}. "plan": "tour" (POI ids in
  // order), "route" (home, the POIs, home: [x, y, z]), "arrivals" ({poi_id,
  // planned_s: service start, entry_s: within the arrival radius}),
  // "prize", "prize_bound", "gap" (relative), "optimal", "prize_optimal",
  // "travel_time_s", "return_s" (mission time back above home), "method",
  // "solve_s", "not_planned" (POI ids left out of the tour); "dispatched"
  // (note_dispatched) or null.
  nlohmann::json state_json() const;

  // The current plan was dispatched as `mission_id`: its POIs' prizes stay
  // in the state ("dispatched": {mission_id, plan_version, prizes: [[poi_id,
  // prize], ...]}), so that the page can add up the prize collected on that
  // mission (no topic carries prizes) whatever is edited afterwards.
  void note_dispatched(uint32_t mission_id);

  uint64_t version() const { return version_; }
  // The accepted plan's mission and route (what a dispatch would fly);
  // nullopt before the first accepted plan.
  const std::optional<groundstation::TimedRoute>& route() const { return route_; }
  const groundstation::MissionConfig& mission() const { return mission_; }

 private:
  // Plans `input`; on success it becomes the editor's state.
  EditorAnswer accept(groundstation::MissionInput input);
  EditorAnswer refuse(int status, const std::string& reason) const;

  groundstation::MissionConfig mission_;
  Eigen::Vector3d home_;
  double arrival_radius_m_;
  uint64_t version_ = 0;
  groundstation::MissionInput input_;
  std::optional<groundstation::TimedRoute> route_;
  nlohmann::json dispatched_ = nullptr;
};

// A POI file as the ground station reads it: YAML for .yaml/.yml, else CSV.
// Throws the reader's error (ConfigError, naming the file and line).
groundstation::MissionInput read_poi_file(const std::string& path);

// The POIs of a plan request, checked against `area` (when set): every
// field named with the POI it belongs to. Throws ConfigError with the
// reason (the editor turns it into a refusal).
std::vector<groundstation::Poi> pois_from_json(const nlohmann::json& pois,
                                               const std::optional<groundstation::Area>& area);
nlohmann::json poi_json(const groundstation::Poi& poi);

}  // namespace swarm::console
