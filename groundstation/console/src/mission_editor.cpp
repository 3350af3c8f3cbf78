#include "swarm/console/mission_editor.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "swarm/groundstation/fleet.hpp"
#include "swarm/groundstation/poi_io.hpp"

namespace swarm::console {
namespace {

using groundstation::Area;
using groundstation::MissionInput;
using groundstation::Poi;

nlohmann::json vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

// "POI 3 (triage)" or "POI #2" (its place in the list) before the id is known.
std::string poi_label(const nlohmann::json& j, size_t index) {
  if (j.is_object() && j.contains("id") && j["id"].is_number_unsigned()) {
    std::string s = "POI " + std::to_string(j["id"].get<uint64_t>());
    if (j.contains("name") && j["name"].is_string() && !j["name"].get<std::string>().empty())
      s += " (" + j["name"].get<std::string>() + ")";
    return s;
  }
  return "POI #" + std::to_string(index + 1);
}

double finite_number(const nlohmann::json& j, const char* key, const std::string& who,
                     bool required, double fallback) {
  if (!j.contains(key)) {
    if (required) throw ConfigError(who + ": field '" + key + "' is missing");
    return fallback;
  }
  const nlohmann::json& v = j[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw ConfigError(who + ": field '" + key + "' must be a finite number");
  return v.get<double>();
}

std::string sensor_text(const std::set<std::string>& sensors) {
  std::string s;
  for (const std::string& name : sensors) s += (s.empty() ? "" : ";") + name;
  return s;
}

}  // namespace

nlohmann::json poi_json(const Poi& p) {
  return {{"id", p.id},
          {"name", p.name},
          {"position", vec(p.position)},
          {"prize", p.prize},
          {"window_open_s", p.window_open_s},
          {"window_close_s", p.window_close_s},
          {"service_s", p.service_s},
          {"sensors", sensor_text(p.sensors)}};
}

std::vector<Poi> pois_from_json(const nlohmann::json& pois, const std::optional<Area>& area) {
  if (!pois.is_array()) throw ConfigError("field 'pois' must be an array of POIs");
  const std::set<std::string> known = {
      "id", "name", "position", "prize", "window_open_s", "window_close_s", "service_s", "sensors"};
  std::vector<Poi> out;
  std::map<uint32_t, size_t> seen;
  for (size_t i = 0; i < pois.size(); ++i) {
    const nlohmann::json& j = pois[i];
    const std::string who = poi_label(j, i);
    if (!j.is_object()) throw ConfigError(who + ": must be a JSON object");
    for (const auto& [key, value] : j.items()) {
      if (!known.count(key)) throw ConfigError(who + ": unknown field '" + key + "'");
    }
    Poi p;
    if (!j.contains("id") || !j["id"].is_number_unsigned() || j["id"].get<uint64_t>() < 1 ||
        j["id"].get<uint64_t>() > std::numeric_limits<uint32_t>::max()) {
      throw ConfigError(who + ": field 'id' must be an integer in [1, 4294967295]");
    }
    p.id = static_cast<uint32_t>(j["id"].get<uint64_t>());
    if (auto [it, inserted] = seen.emplace(p.id, i); !inserted) {
      throw ConfigError(who + ": the id is used twice (entries " + std::to_string(it->second + 1) +
                        " and " + std::to_string(i + 1) + ")");
    }
    if (j.contains("name")) {
      if (!j["name"].is_string()) throw ConfigError(who + ": field 'name' must be a string");
      p.name = j["name"].get<std::string>();
    }
    if (!j.contains("position") || !j["position"].is_array() || j["position"].size() != 3) {
      throw ConfigError(who + ": field 'position' must be [x, y, z] in metres");
    }
    for (int a = 0; a < 3; ++a) {
      const nlohmann::json& c = j["position"][a];
      if (!c.is_number() || !std::isfinite(c.get<double>()))
        throw ConfigError(who + ": field 'position' must hold three finite numbers");
      p.position[a] = c.get<double>();
    }
    p.prize = finite_number(j, "prize", who, true, 0.0);
    p.window_open_s = finite_number(j, "window_open_s", who, true, 0.0);
    p.window_close_s = finite_number(j, "window_close_s", who, true, 0.0);
    p.service_s = finite_number(j, "service_s", who, false, 0.0);
    if (p.prize < 0) throw ConfigError(who + ": the prize must be non-negative");
    if (p.service_s < 0) throw ConfigError(who + ": the service time must be non-negative");
    if (p.window_open_s < 0) throw ConfigError(who + ": the window cannot open before 0 s");
    if (p.window_close_s < p.window_open_s) {
      std::ostringstream s;
      s << who << ": the window closes at " << p.window_close_s << " s, before it opens at "
        << p.window_open_s << " s";
      throw ConfigError(s.str());
    }
    if (j.contains("sensors")) {
      if (!j["sensors"].is_string())
        throw ConfigError(who + ": field 'sensors' must be a string such as \"thermal;gas\"");
      p.sensors = groundstation::parse_sensor_list(j["sensors"].get<std::string>(),
                                                   who + ", field 'sensors'");
    }
    if (area && !area->contains(p.position)) {
      throw ConfigError(who + ": position " + format_vector(p.position) +
                        " lies outside the mission area " + format_vector(area->min) + " .. " +
                        format_vector(area->max));
    }
    out.push_back(std::move(p));
  }
  return out;
}

MissionEditor::MissionEditor(groundstation::MissionConfig mission, const Eigen::Vector3d& home,
                             double arrival_radius_m)
    : mission_(std::move(mission)), home_(home), arrival_radius_m_(arrival_radius_m) {
  input_.source = "the page";
  input_.home = home;
}

EditorAnswer MissionEditor::refuse(int status, const std::string& reason) const {
  return {status, {{"ok", false}, {"error", reason}, {"version", version_}}};
}

EditorAnswer MissionEditor::accept(MissionInput input) {
  groundstation::TimedRoute route;
  try {
    route = groundstation::make_route(mission_, input, home_, arrival_radius_m_);
  } catch (const std::exception& e) {
    // No tour that the central reference can fly, or the planner refused
    // the problem: nothing changes.
    return refuse(422, std::string("cannot plan: ") + e.what());
  }
  input_ = std::move(input);
  route_ = std::move(route);
  ++version_;
  nlohmann::json body = state_json();
  body["ok"] = true;
  return {200, std::move(body)};
}

groundstation::MissionInput read_poi_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return (ext == ".yaml" || ext == ".yml") ? groundstation::read_poi_yaml(path)
                                           : groundstation::read_poi_csv(path);
}

EditorAnswer MissionEditor::plan_scenario_file() {
  if (mission_.poi_file.empty()) return refuse(404, "the scenario's mission has no poi_file");
  MissionInput input;
  try {
    input = read_poi_file(mission_.poi_file);
  } catch (const std::exception& e) {
    return refuse(400, e.what());
  }
  return accept(std::move(input));
}

EditorAnswer MissionEditor::load_file(std::string_view body) {
  if (body.size() > kMaxPlanBodyBytes)
    return refuse(413, "request body over " + std::to_string(kMaxPlanBodyBytes) + " bytes");
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return refuse(400, "request body is not a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (key != "name" && key != "text") return refuse(400, "unknown field '" + key + "'");
  }
  if (!j.contains("name") || !j["name"].is_string() || !j.contains("text") ||
      !j["text"].is_string()) {
    return refuse(400, "fields 'name' (the file name) and 'text' (its content) are required");
  }
  const std::string name = j["name"].get<std::string>();
  const std::string ext = std::filesystem::path(name).extension().string();
  MissionInput input;
  try {
    if (ext == ".yaml" || ext == ".yml") {
      input = groundstation::parse_poi_yaml(j["text"].get<std::string>(), name);
    } else if (ext == ".csv") {
      input = groundstation::parse_poi_csv(j["text"].get<std::string>(), name);
    } else {
      return refuse(400, name + ": a POI file ends in .csv, .yaml or .yml");
    }
  } catch (const std::exception& e) {
    return refuse(400, e.what());
  }
  return accept(std::move(input));
}

EditorAnswer MissionEditor::plan(std::string_view body) {
  if (body.size() > kMaxPlanBodyBytes)
    return refuse(413, "request body over " + std::to_string(kMaxPlanBodyBytes) + " bytes");
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return refuse(400, "request body is not a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (key != "pois") return refuse(400, "unknown field '" + key + "'");
  }
  if (!j.contains("pois")) return refuse(400, "field 'pois' is missing");
  MissionInput input = input_;
  try {
    input.pois = pois_from_json(j["pois"], input.area);
  } catch (const std::exception& e) {
    return refuse(400, e.what());
  }
  if (input.source.find("edited on the page") == std::string::npos)
    input.source += ", edited on the page";
  return accept(std::move(input));
}

void MissionEditor::note_dispatched(uint32_t mission_id) {
  nlohmann::json prizes = nlohmann::json::array();
  if (route_) {
    for (const groundstation::RouteWaypoint& w : route_->waypoints)
      prizes.push_back({w.poi_id, w.prize});
  }
  dispatched_ = {{"mission_id", mission_id}, {"plan_version", version_}, {"prizes", prizes}};
}

nlohmann::json MissionEditor::state_json() const {
  nlohmann::json pois = nlohmann::json::array();
  for (const Poi& p : input_.pois) pois.push_back(poi_json(p));
  nlohmann::json area = nullptr;
  if (input_.area) area = {{"min", vec(input_.area->min)}, {"max", vec(input_.area->max)}};
  nlohmann::json plan = nullptr;
  if (route_) {
    nlohmann::json tour = nlohmann::json::array(), arrivals = nlohmann::json::array();
    nlohmann::json path = nlohmann::json::array({vec(home_)});
    std::set<uint32_t> in_tour;
    for (const groundstation::RouteWaypoint& w : route_->waypoints) {
      tour.push_back(w.poi_id);
      in_tour.insert(w.poi_id);
      path.push_back(vec(w.position));
      arrivals.push_back({{"poi_id", w.poi_id},
                          {"planned_s", w.planned_arrival_s},
                          {"entry_s", w.planned_entry_s}});
    }
    path.push_back(vec(home_));
    nlohmann::json left_out = nlohmann::json::array();
    for (const Poi& p : input_.pois) {
      if (!in_tour.count(p.id)) left_out.push_back(p.id);
    }
    plan = {{"tour", tour},
            {"route", path},
            {"arrivals", arrivals},
            {"return_s", route_->planned_return_s},
            {"not_planned", left_out}};
    if (const auto& r = route_->plan) {
      plan["prize"] = r->prize;
      plan["prize_bound"] = r->prize_bound;
      plan["gap"] = r->relative_gap;
      plan["optimal"] = r->optimal;
      plan["prize_optimal"] = r->prize_optimal;
      plan["travel_time_s"] = r->travel_time_s;
      plan["method"] = r->method;
      plan["solve_s"] = r->seconds;
    }
  }
  return {{"version", version_},
          {"source", input_.source},
          {"home", vec(home_)},
          {"area", area},
          {"start_time_s", input_.start_time_s},
          {"pois", pois},
          {"plan", plan},
          {"dispatched", dispatched_}};
}

}  // namespace swarm::console
