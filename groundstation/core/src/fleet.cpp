#include "swarm/groundstation/fleet.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "swarm/common/config.hpp"
#include "text_file.hpp"

namespace swarm::groundstation {
namespace {

constexpr const char* kFleetHeader[] = {
    "uav_id",     "model",         "max_speed_m_s", "flight_duration_s",
    "payload_kg", "body_radius_m", "sensors"};
constexpr std::size_t kFleetFields = std::size(kFleetHeader);
constexpr double kMaxUavId = 65535.0;

std::vector<std::string> split_on(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(detail::trim(field));
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

bool valid_sensor_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

bool UavCapabilities::has_specialized_payload() const {
  for (const auto& s : sensors) {
    if (s != kNavigationSensor) return true;
  }
  return false;
}

std::set<std::string> parse_sensor_list(const std::string& text, const std::string& where) {
  std::set<std::string> out;
  if (detail::trim(text).empty()) return out;
  for (std::string s : split_on(text, ';')) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!valid_sensor_name(s)) {
      throw ConfigError(where + ": sensor name '" + s +
                        "' must be non-empty and use only a-z, 0-9, '_' or '-'");
    }
    out.insert(s);
  }
  return out;
}

std::string capability_error(const UavCapabilities& u) {
  if (u.uav_id == 0) return "uav_id must be in [1, 65535]";
  if (u.model.empty()) return "model must not be empty";
  if (!(u.max_speed_m_s > 0.0) || !std::isfinite(u.max_speed_m_s)) {
    return "max_speed_m_s must be positive and finite";
  }
  if (!(u.flight_duration_s > 0.0) || !std::isfinite(u.flight_duration_s)) {
    return "flight_duration_s must be positive and finite";
  }
  if (!(u.payload_kg >= 0.0) || !std::isfinite(u.payload_kg)) {
    return "payload_kg must be non-negative and finite";
  }
  if (!(u.body_radius_m > 0.0) || !std::isfinite(u.body_radius_m)) {
    return "body_radius_m must be positive and finite";
  }
  for (const auto& s : u.sensors) {
    if (!valid_sensor_name(s)) return "sensor name '" + s + "' is invalid";
  }
  return "";
}

std::vector<UavCapabilities> read_fleet_csv(const std::string& path) {
  return parse_fleet_csv(detail::read_text_file(path), path);
}

std::vector<UavCapabilities> parse_fleet_csv(const std::string& text, const std::string& origin) {
  std::vector<UavCapabilities> fleet;
  std::map<int, std::size_t> id_lines;
  bool have_header = false;
  const auto lines = detail::split_lines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::size_t line = k + 1;
    const std::string at = origin + ":" + std::to_string(line);
    const std::string trimmed = detail::trim(lines[k]);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const auto f = split_on(trimmed, ',');
    if (!have_header) {
      for (std::size_t c = 0; c < kFleetFields; ++c) {
        if (c >= f.size() || f[c] != kFleetHeader[c]) {
          throw ConfigError(at + ": header must read 'uav_id,model,max_speed_m_s," +
                            "flight_duration_s,payload_kg,body_radius_m,sensors'");
        }
      }
      have_header = true;
      continue;
    }
    if (f.size() != kFleetFields && f.size() != kFleetFields - 1) {
      throw ConfigError(at + ": a UAV row needs " + std::to_string(kFleetFields) + " fields, got " +
                        std::to_string(f.size()));
    }
    auto number = [&](std::size_t c) {
      double v = 0.0;
      if (!detail::parse_finite(f[c], &v)) {
        throw ConfigError(at + ": field '" + kFleetHeader[c] + "' must be a finite number, got '" +
                          f[c] + "'");
      }
      return v;
    };
    UavCapabilities u;
    const double id = number(0);
    if (id < 1 || id > kMaxUavId || id != std::floor(id)) {
      throw ConfigError(at + ": field 'uav_id' must be an integer in [1, 65535], got '" + f[0] +
                        "'");
    }
    u.uav_id = static_cast<std::uint16_t>(id);
    if (auto [it, inserted] = id_lines.emplace(u.uav_id, line); !inserted) {
      throw ConfigError(at + ": field 'uav_id' duplicates id " + f[0] + " of line " +
                        std::to_string(it->second));
    }
    u.model = f[1];
    u.max_speed_m_s = number(2);
    u.flight_duration_s = number(3);
    u.payload_kg = number(4);
    u.body_radius_m = number(5);
    u.sensors = f.size() == kFleetFields ? parse_sensor_list(f[6], at + ": field 'sensors'")
                                         : std::set<std::string>{};
    const std::string error = capability_error(u);
    if (!error.empty()) throw ConfigError(at + ": " + error);
    fleet.push_back(u);
  }
  if (!have_header) throw ConfigError(origin + ": missing the header row 'uav_id,model,...'");
  return fleet;
}

std::string format_fleet(const std::vector<UavCapabilities>& fleet) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%6s  %-20s %9s %11s %8s %8s  %s\n", "uav_id", "model",
                "speed[m/s]", "flight[s]", "load[kg]", "rad[m]", "sensors");
  out << buf;
  for (const auto& u : fleet) {
    std::string sensors;
    for (const auto& s : u.sensors) sensors += (sensors.empty() ? "" : ";") + s;
    std::snprintf(buf, sizeof buf, "%6u  %-20s %9.2f %11.1f %8.2f %8.2f  %s\n", u.uav_id,
                  u.model.substr(0, 20).c_str(), u.max_speed_m_s, u.flight_duration_s, u.payload_kg,
                  u.body_radius_m, sensors.c_str());
    out << buf;
  }
  return out.str();
}

}  // namespace swarm::groundstation
