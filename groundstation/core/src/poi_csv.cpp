#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "swarm/common/config.hpp"
#include "swarm/groundstation/fleet.hpp"
#include "swarm/groundstation/poi_io.hpp"
#include "text_file.hpp"

namespace swarm::groundstation {
namespace {

constexpr const char* kHeaderFields[] = {"id",          "name",         "x",      "y", "z", "prize",
                                         "window_open", "window_close", "service"};
constexpr std::size_t kPoiFieldCount = std::size(kHeaderFields);
// The optional column after the required ones: the POI's sensors.
constexpr const char* kSensorsField = "sensors";
constexpr std::uint32_t kMaxPoiId = std::numeric_limits<std::uint32_t>::max();

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(detail::trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

class CsvReader {
 public:
  explicit CsvReader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(std::size_t line, const std::string& field,
                         const std::string& what) const {
    throw ConfigError(origin_ + ":" + std::to_string(line) + ": field '" + field + "' " + what);
  }

  double number(std::size_t line, const std::string& field, const std::string& token) const {
    double v = 0.0;
    if (!detail::parse_finite(token, &v)) {
      fail(line, field, "must be a finite number, got '" + token + "'");
    }
    return v;
  }

  void expect_count(std::size_t line, const std::string& what, const std::vector<std::string>& f,
                    std::size_t count) const {
    if (f.size() != count) {
      throw ConfigError(origin_ + ":" + std::to_string(line) + ": " + what + " row needs " +
                        std::to_string(count) + " fields, got " + std::to_string(f.size()));
    }
  }

  const std::string& origin() const { return origin_; }

 private:
  std::string origin_;
};

}  // namespace

MissionInput read_poi_csv(const std::string& path) {
  return parse_poi_csv(detail::read_text_file(path), path);
}

MissionInput parse_poi_csv(const std::string& text, const std::string& origin) {
  const CsvReader csv(origin);
  MissionInput mission;
  mission.source = origin;
  bool have_home = false;
  bool have_header = false;
  bool have_sensors = false;
  std::size_t home_line = 0;
  std::map<std::uint32_t, std::size_t> id_lines;
  std::vector<std::size_t> poi_lines;
  const auto lines = detail::split_lines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::size_t line = k + 1;
    const std::string trimmed = detail::trim(lines[k]);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const auto f = split_commas(trimmed);
    if (!have_header) {
      if (f[0] == "home") {
        csv.expect_count(line, "home", f, 4);
        mission.home = {csv.number(line, "home.x", f[1]), csv.number(line, "home.y", f[2]),
                        csv.number(line, "home.z", f[3])};
        have_home = true;
        home_line = line;
      } else if (f[0] == "start_time") {
        csv.expect_count(line, "start_time", f, 2);
        mission.start_time_s = csv.number(line, "start_time", f[1]);
      } else if (f[0] == "area") {
        csv.expect_count(line, "area", f, 7);
        Area area;
        const char* names[] = {"area.xmin", "area.ymin", "area.zmin",
                               "area.xmax", "area.ymax", "area.zmax"};
        for (int a = 0; a < 3; ++a) {
          area.min[a] = csv.number(line, names[a], f[1 + a]);
          area.max[a] = csv.number(line, names[3 + a], f[4 + a]);
          if (area.max[a] < area.min[a]) {
            csv.fail(line, names[3 + a], "is below its minimum " + f[1 + a]);
          }
        }
        mission.area = area;
      } else if (f[0] == "id") {
        have_sensors = f.size() == kPoiFieldCount + 1 && f.back() == kSensorsField;
        if (f.size() != kPoiFieldCount && !have_sensors) {
          csv.expect_count(line, "header", f, kPoiFieldCount);
        }
        for (std::size_t c = 0; c < kPoiFieldCount; ++c) {
          if (f[c] != kHeaderFields[c]) {
            csv.fail(line, f[c],
                     std::string("is not the expected header column '") + kHeaderFields[c] + "'");
          }
        }
        have_header = true;
      } else {
        csv.fail(line, f[0],
                 "is not a settings row (home, start_time, area) nor the header row 'id,...'");
      }
      continue;
    }
    csv.expect_count(line, "POI", f, kPoiFieldCount + (have_sensors ? 1 : 0));
    Poi poi;
    const double id = csv.number(line, "id", f[0]);
    if (id < 1 || id > kMaxPoiId || id != std::floor(id)) {
      csv.fail(line, "id",
               "must be an integer in [1, " + std::to_string(kMaxPoiId) + "], got '" + f[0] + "'");
    }
    poi.id = static_cast<std::uint32_t>(id);
    if (auto [it, inserted] = id_lines.emplace(poi.id, line); !inserted) {
      csv.fail(line, "id", "duplicates id " + f[0] + " of line " + std::to_string(it->second));
    }
    poi.name = f[1];
    poi.position = {csv.number(line, "x", f[2]), csv.number(line, "y", f[3]),
                    csv.number(line, "z", f[4])};
    poi.prize = csv.number(line, "prize", f[5]);
    poi.window_open_s = csv.number(line, "window_open", f[6]);
    poi.window_close_s = csv.number(line, "window_close", f[7]);
    poi.service_s = csv.number(line, "service", f[8]);
    if (have_sensors) {
      poi.sensors =
          parse_sensor_list(f[9], origin + ":" + std::to_string(line) + ": field 'sensors'");
    }
    if (poi.prize < 0) csv.fail(line, "prize", "must be non-negative, got " + f[5]);
    if (poi.service_s < 0) csv.fail(line, "service", "must be non-negative, got " + f[8]);
    if (poi.window_close_s < poi.window_open_s) {
      csv.fail(line, "window_close", "(" + f[7] + ") is before window_open (" + f[6] + ")");
    }
    if (mission.area && !mission.area->contains(poi.position)) {
      // Name the first coordinate that leaves the area.
      constexpr const char* kAxes[] = {"x", "y", "z"};
      int axis = 0;
      while (axis < 2 && poi.position[axis] >= mission.area->min[axis] &&
             poi.position[axis] <= mission.area->max[axis]) {
        ++axis;
      }
      csv.fail(line, kAxes[axis],
               "position (" + f[2] + ", " + f[3] + ", " + f[4] + ") lies outside the mission area");
    }
    mission.pois.push_back(poi);
    poi_lines.push_back(line);
  }
  if (!have_home) throw ConfigError(origin + ": missing the 'home,X,Y,Z' row");
  if (!have_header) throw ConfigError(origin + ": missing the header row 'id,name,x,...'");
  if (mission.area && !mission.area->contains(mission.home)) {
    csv.fail(home_line, "home", "lies outside the mission area");
  }
  return mission;
}

}  // namespace swarm::groundstation
