#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "swarm/common/config.hpp"
#include "swarm/groundstation/fleet.hpp"
#include "swarm/groundstation/poi_io.hpp"

namespace swarm::groundstation {
namespace {

constexpr unsigned kMaxPoiId = std::numeric_limits<unsigned>::max();

std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

MissionInput mission_from(const ConfigNode& root) {
  MissionInput mission;
  mission.source = root.file();
  root.require("home", mission.home);
  root.read("start_time_s", mission.start_time_s);
  if (auto area_node = root.optional_child("area")) {
    Area area;
    area_node->require("min", area.min);
    area_node->require("max", area.max);
    area_node->reject_unknown_keys();
    for (int a = 0; a < 3; ++a) {
      if (area.max[a] < area.min[a]) area_node->fail("max", "is below 'min' on some axis");
    }
    mission.area = area;
    if (!area.contains(mission.home)) {
      root.fail("home", format_vector(mission.home) + " lies outside the mission area");
    }
  }
  std::map<std::uint32_t, std::string> seen;
  if (!root.has("pois")) root.fail("pois", "is required but missing");
  for (const ConfigNode& n : root.child_list("pois")) {
    Poi poi;
    unsigned id = 0;
    n.require("id", id, Bounds<unsigned>{1, kMaxPoiId});
    poi.id = id;
    n.read("name", poi.name);
    n.require("position", poi.position);
    n.require("prize", poi.prize);
    n.require("window_open_s", poi.window_open_s);
    n.require("window_close_s", poi.window_close_s);
    n.read("service_s", poi.service_s);
    std::string sensors;
    n.read("sensors", sensors);
    poi.sensors = parse_sensor_list(sensors, n.where("sensors"));
    n.reject_unknown_keys();
    if (poi.prize < 0) n.fail("prize", "must be non-negative");
    if (poi.service_s < 0) n.fail("service_s", "must be non-negative");
    if (poi.window_close_s < poi.window_open_s) {
      n.fail("window_close_s", "is before window_open_s");
    }
    if (auto [it, inserted] = seen.emplace(poi.id, n.where("id")); !inserted) {
      n.fail("id", "duplicates the id at " + it->second);
    }
    if (mission.area && !mission.area->contains(poi.position)) {
      n.fail("position", format_vector(poi.position) + " lies outside the mission area");
    }
    mission.pois.push_back(poi);
  }
  root.reject_unknown_keys();
  return mission;
}

}  // namespace

MissionInput read_poi_yaml(const std::string& path) {
  return mission_from(ConfigNode::load_file(path));
}

MissionInput parse_poi_yaml(const std::string& text, const std::string& origin) {
  return mission_from(ConfigNode::from_string(text, origin));
}

}  // namespace swarm::groundstation
