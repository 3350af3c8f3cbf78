// The fleet capabilities database: one SQLite file, and the fleet's state
// (availability, remaining endurance, flown sorties).
//
// Schema (version 2, PRAGMA user_version = 2):
//   CREATE TABLE uav (
//     uav_id            INTEGER PRIMARY KEY CHECK (uav_id BETWEEN 1 AND 65535),
//     model             TEXT    NOT NULL,
//     max_speed_m_s     REAL    NOT NULL CHECK (max_speed_m_s > 0),
//     flight_duration_s REAL    NOT NULL CHECK (flight_duration_s > 0),
//     payload_kg        REAL    NOT NULL CHECK (payload_kg >= 0),
//     body_radius_m     REAL    NOT NULL CHECK (body_radius_m > 0),
//     available         INTEGER NOT NULL DEFAULT 1 CHECK (available IN (0, 1)),
//     remaining_endurance_s REAL NOT NULL CHECK (remaining_endurance_s >= 0));
//   CREATE TABLE uav_sensor (
//     uav_id INTEGER NOT NULL REFERENCES uav(uav_id) ON DELETE CASCADE,
//     sensor TEXT    NOT NULL,
//     PRIMARY KEY (uav_id, sensor));
//   CREATE TABLE sortie (
//     sortie_id  INTEGER PRIMARY KEY AUTOINCREMENT,
//     uav_id     INTEGER NOT NULL REFERENCES uav(uav_id) ON DELETE CASCADE,
//     mission_id INTEGER NOT NULL,
//     recorded   TEXT    NOT NULL,   -- UTC, ISO 8601, SQLite's clock
//     flown_s    REAL    NOT NULL CHECK (flown_s >= 0),
//     outcome    TEXT    NOT NULL);
// Opening a file creates the schema when it is absent, upgrades a version 1
// file (every UAV available, on a full battery, no sorties) and refuses any
// other version. Several processes may use one file at once: every write is
// one IMMEDIATE transaction and a locked file is retried for
// kBusyTimeoutMs before an error.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm/groundstation/fleet.hpp"

struct sqlite3;

namespace swarm::groundstation {

// ms a connection waits for another writer's lock before it fails; a
// mission's sortie write takes well under a second.
inline constexpr int kBusyTimeoutMs = 10000;

// One UAV with its state.
struct FleetEntry {
  UavCapabilities uav;
  bool available = true;             // false: grounded by the operator
  double remaining_endurance_s = 0;  // on its current battery [s]
  int sorties = 0;                   // sorties recorded
  double flown_total_s = 0.0;        // sum of their flown time [s]
};

// One UAV's part of one mission, as the ground station records it.
struct Sortie {
  std::uint16_t uav_id = 0;
  std::uint32_t mission_id = 0;
  double flown_s = 0.0;  // airborne time [s], >= 0
  std::string outcome;   // e.g. "landed", "lost", "standby"
};

// Every UAV on a full battery, available: the state of a fleet CSV.
std::vector<FleetEntry> fresh_fleet_state(const std::vector<UavCapabilities>& fleet);

class FleetDatabase {
 public:
  // Throws ConfigError naming the file when it cannot be opened or created.
  explicit FleetDatabase(const std::string& path);

  // Inserts one UAV; throws ConfigError when invalid or the id exists.
  void add(const UavCapabilities& uav);
  // Inserts every row of a fleet CSV in one transaction (all or nothing);
  // `replace` overwrites UAVs whose id exists instead of failing (their
  // state and sorties start afresh).
  void import(const std::vector<UavCapabilities>& fleet, bool replace);
  bool remove(std::uint16_t uav_id);
  // Ordered by uav_id.
  std::vector<UavCapabilities> list() const;
  // The UAVs with their state, ordered by uav_id.
  std::vector<FleetEntry> status() const;

  // Appends the sorties and takes their flown time off each UAV's remaining
  // endurance (not below 0), in one transaction. Throws ConfigError for an
  // unknown UAV or a negative time; nothing is written then.
  void record_sorties(const std::vector<Sortie>& sorties);
  std::vector<Sortie> sorties(std::uint16_t uav_id) const;
  // Grounds (false) or releases (true) a UAV; throws for an unknown id.
  void set_available(std::uint16_t uav_id, bool available);
  // A full battery: remaining endurance back to the flight duration.
  void recharge(std::uint16_t uav_id);

  const std::string& path() const { return path_; }

 private:
  struct Closer {
    void operator()(sqlite3* db) const;
  };
  void execute(const std::string& sql) const;
  void insert(const UavCapabilities& uav, bool replace);
  // Runs `body` inside BEGIN IMMEDIATE ... COMMIT; rolls back on a throw.
  template <class F>
  void transaction(F&& body);
  void require_uav(std::uint16_t uav_id) const;

  std::string path_;
  std::unique_ptr<sqlite3, Closer> db_;
};

// The fleet table with state, for `groundstation fleet list`.
std::string format_fleet_status(const std::vector<FleetEntry>& fleet);

}  // namespace swarm::groundstation
