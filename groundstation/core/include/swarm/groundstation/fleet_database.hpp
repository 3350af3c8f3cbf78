// The fleet capabilities database: one SQLite file.
//
// Schema (version 1, PRAGMA user_version = 1):
//   CREATE TABLE uav (
//     uav_id            INTEGER PRIMARY KEY CHECK (uav_id BETWEEN 1 AND 65535),
//     model             TEXT    NOT NULL,
//     max_speed_m_s     REAL    NOT NULL CHECK (max_speed_m_s > 0),
//     flight_duration_s REAL    NOT NULL CHECK (flight_duration_s > 0),
//     payload_kg        REAL    NOT NULL CHECK (payload_kg >= 0),
//     body_radius_m     REAL    NOT NULL CHECK (body_radius_m > 0));
//   CREATE TABLE uav_sensor (
//     uav_id INTEGER NOT NULL REFERENCES uav(uav_id) ON DELETE CASCADE,
//     sensor TEXT    NOT NULL,
//     PRIMARY KEY (uav_id, sensor));
// Opening a file creates the schema when it is absent and refuses a file
// whose user_version is not 1.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "swarm/groundstation/fleet.hpp"

struct sqlite3;

namespace swarm::groundstation {

class FleetDatabase {
 public:
  // Throws ConfigError naming the file when it cannot be opened or created.
  explicit FleetDatabase(const std::string& path);

  // Inserts one UAV; throws ConfigError when invalid or the id exists.
  void add(const UavCapabilities& uav);
  // Inserts every row of a fleet CSV in one transaction (all or nothing);
  // `replace` overwrites UAVs whose id exists instead of failing.
  void import(const std::vector<UavCapabilities>& fleet, bool replace);
  bool remove(std::uint16_t uav_id);
  // Ordered by uav_id.
  std::vector<UavCapabilities> list() const;

  const std::string& path() const { return path_; }

 private:
  struct Closer {
    void operator()(sqlite3* db) const;
  };
  void execute(const std::string& sql) const;
  void insert(const UavCapabilities& uav, bool replace);

  std::string path_;
  std::unique_ptr<sqlite3, Closer> db_;
};

}  // namespace swarm::groundstation
