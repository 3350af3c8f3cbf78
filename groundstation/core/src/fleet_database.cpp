#include "swarm/groundstation/fleet_database.hpp"

#include <sqlite3.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "swarm/common/config.hpp"

namespace swarm::groundstation {
namespace {

constexpr int kSchemaVersion = 2;

constexpr const char* kSchemaSql = R"sql(
CREATE TABLE uav (
  uav_id            INTEGER PRIMARY KEY CHECK (uav_id BETWEEN 1 AND 65535),
  model             TEXT    NOT NULL,
  max_speed_m_s     REAL    NOT NULL CHECK (max_speed_m_s > 0),
  flight_duration_s REAL    NOT NULL CHECK (flight_duration_s > 0),
  payload_kg        REAL    NOT NULL CHECK (payload_kg >= 0),
  body_radius_m     REAL    NOT NULL CHECK (body_radius_m > 0),
  available         INTEGER NOT NULL DEFAULT 1 CHECK (available IN (0, 1)),
  remaining_endurance_s REAL NOT NULL CHECK (remaining_endurance_s >= 0));
CREATE TABLE uav_sensor (
  uav_id INTEGER NOT NULL REFERENCES uav(uav_id) ON DELETE CASCADE,
  sensor TEXT    NOT NULL,
  PRIMARY KEY (uav_id, sensor));
)sql";

constexpr const char* kSortieSql = R"sql(
CREATE TABLE sortie (
  sortie_id  INTEGER PRIMARY KEY AUTOINCREMENT,
  uav_id     INTEGER NOT NULL REFERENCES uav(uav_id) ON DELETE CASCADE,
  mission_id INTEGER NOT NULL,
  recorded   TEXT    NOT NULL,
  flown_s    REAL    NOT NULL CHECK (flown_s >= 0),
  outcome    TEXT    NOT NULL);
PRAGMA user_version = 2;
)sql";

// Version 1 had neither state nor sorties: every UAV becomes available on a
// full battery.
constexpr const char* kUpgradeFrom1Sql = R"sql(
ALTER TABLE uav ADD COLUMN available INTEGER NOT NULL DEFAULT 1 CHECK (available IN (0, 1));
ALTER TABLE uav ADD COLUMN remaining_endurance_s REAL NOT NULL DEFAULT 0
  CHECK (remaining_endurance_s >= 0);
UPDATE uav SET remaining_endurance_s = flight_duration_s;
)sql";

// Finalizes a prepared statement when it leaves scope.
struct Statement {
  sqlite3_stmt* handle = nullptr;
  Statement(sqlite3* db, const char* sql, const std::string& path) {
    if (sqlite3_prepare_v2(db, sql, -1, &handle, nullptr) != SQLITE_OK) {
      throw ConfigError(path + ": fleet database error: " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(handle); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
};

std::string text_column(sqlite3_stmt* s, int column) {
  const unsigned char* t = sqlite3_column_text(s, column);
  return t ? reinterpret_cast<const char*>(t) : "";
}

}  // namespace

std::vector<FleetEntry> fresh_fleet_state(const std::vector<UavCapabilities>& fleet) {
  std::vector<FleetEntry> out;
  for (const UavCapabilities& u : fleet) {
    FleetEntry e;
    e.uav = u;
    e.remaining_endurance_s = u.flight_duration_s;
    out.push_back(e);
  }
  return out;
}

void FleetDatabase::Closer::operator()(sqlite3* db) const { sqlite3_close(db); }

FleetDatabase::FleetDatabase(const std::string& path) : path_(path) {
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  db_.reset(raw);  // sqlite3_open_v2 allocates a handle even on failure
  if (rc != SQLITE_OK) {
    throw ConfigError(
        path + ": cannot open fleet database: " + (raw ? sqlite3_errmsg(raw) : "out of memory"));
  }
  sqlite3_busy_timeout(db_.get(), kBusyTimeoutMs);
  execute("PRAGMA foreign_keys = ON;");
  // The version check and the schema change are one write transaction, so
  // that two processes opening a new file do not both create it.
  transaction([&] {
    int version = 0;
    {
      Statement s(db_.get(), "PRAGMA user_version;", path_);
      if (sqlite3_step(s.handle) == SQLITE_ROW) version = sqlite3_column_int(s.handle, 0);
    }
    if (version == 0) {
      execute(kSchemaSql);
      execute(kSortieSql);
    } else if (version == 1) {
      execute(kUpgradeFrom1Sql);
      execute(kSortieSql);
    } else if (version != kSchemaVersion) {
      throw ConfigError(path_ + ": fleet database schema version " + std::to_string(version) +
                        " is not a supported version (1 or " + std::to_string(kSchemaVersion) +
                        ")");
    }
  });
}

void FleetDatabase::execute(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    throw ConfigError(path_ + ": fleet database error: " + text);
  }
}

template <class F>
void FleetDatabase::transaction(F&& body) {
  execute("BEGIN IMMEDIATE;");
  try {
    body();
  } catch (...) {
    sqlite3_exec(db_.get(), "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
  execute("COMMIT;");
}

void FleetDatabase::insert(const UavCapabilities& uav, bool replace) {
  const std::string error = capability_error(uav);
  if (!error.empty()) {
    throw ConfigError(path_ + ": UAV " + std::to_string(uav.uav_id) + ": " + error);
  }
  if (replace) {
    Statement del(db_.get(), "DELETE FROM uav WHERE uav_id = ?1;", path_);
    sqlite3_bind_int(del.handle, 1, uav.uav_id);
    if (sqlite3_step(del.handle) != SQLITE_DONE) {
      throw ConfigError(path_ + ": cannot replace UAV " + std::to_string(uav.uav_id) + ": " +
                        sqlite3_errmsg(db_.get()));
    }
  }
  {
    Statement s(db_.get(),
                "INSERT INTO uav (uav_id, model, max_speed_m_s, flight_duration_s, payload_kg, "
                "body_radius_m, available, remaining_endurance_s) "
                "VALUES (?1, ?2, ?3, ?4, ?5, ?6, 1, ?4);",
                path_);
    sqlite3_bind_int(s.handle, 1, uav.uav_id);
    sqlite3_bind_text(s.handle, 2, uav.model.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_double(s.handle, 3, uav.max_speed_m_s);
    sqlite3_bind_double(s.handle, 4, uav.flight_duration_s);
    sqlite3_bind_double(s.handle, 5, uav.payload_kg);
    sqlite3_bind_double(s.handle, 6, uav.body_radius_m);
    if (sqlite3_step(s.handle) != SQLITE_DONE) {
      throw ConfigError(path_ + ": cannot add UAV " + std::to_string(uav.uav_id) + ": " +
                        sqlite3_errmsg(db_.get()));
    }
  }
  for (const auto& sensor : uav.sensors) {
    Statement s(db_.get(), "INSERT INTO uav_sensor (uav_id, sensor) VALUES (?1, ?2);", path_);
    sqlite3_bind_int(s.handle, 1, uav.uav_id);
    sqlite3_bind_text(s.handle, 2, sensor.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(s.handle) != SQLITE_DONE) {
      throw ConfigError(path_ + ": cannot add sensor of UAV " + std::to_string(uav.uav_id) + ": " +
                        sqlite3_errmsg(db_.get()));
    }
  }
}

void FleetDatabase::add(const UavCapabilities& uav) { import({uav}, false); }

void FleetDatabase::import(const std::vector<UavCapabilities>& fleet, bool replace) {
  transaction([&] {
    for (const auto& uav : fleet) insert(uav, replace);
  });
}

bool FleetDatabase::remove(std::uint16_t uav_id) {
  Statement s(db_.get(), "DELETE FROM uav WHERE uav_id = ?1;", path_);
  sqlite3_bind_int(s.handle, 1, uav_id);
  if (sqlite3_step(s.handle) != SQLITE_DONE) {
    throw ConfigError(path_ + ": cannot remove UAV " + std::to_string(uav_id) + ": " +
                      sqlite3_errmsg(db_.get()));
  }
  return sqlite3_changes(db_.get()) > 0;
}

std::vector<UavCapabilities> FleetDatabase::list() const {
  std::vector<UavCapabilities> out;
  for (FleetEntry& e : status()) out.push_back(std::move(e.uav));
  return out;
}

std::vector<FleetEntry> FleetDatabase::status() const {
  std::vector<FleetEntry> out;
  std::map<int, std::size_t> index;
  {
    Statement s(db_.get(),
                "SELECT u.uav_id, u.model, u.max_speed_m_s, u.flight_duration_s, u.payload_kg, "
                "u.body_radius_m, u.available, u.remaining_endurance_s, "
                "(SELECT COUNT(*) FROM sortie o WHERE o.uav_id = u.uav_id), "
                "(SELECT COALESCE(SUM(flown_s), 0) FROM sortie o WHERE o.uav_id = u.uav_id) "
                "FROM uav u ORDER BY u.uav_id;",
                path_);
    while (sqlite3_step(s.handle) == SQLITE_ROW) {
      FleetEntry e;
      UavCapabilities& u = e.uav;
      u.uav_id = static_cast<std::uint16_t>(sqlite3_column_int(s.handle, 0));
      u.model = text_column(s.handle, 1);
      u.max_speed_m_s = sqlite3_column_double(s.handle, 2);
      u.flight_duration_s = sqlite3_column_double(s.handle, 3);
      u.payload_kg = sqlite3_column_double(s.handle, 4);
      u.body_radius_m = sqlite3_column_double(s.handle, 5);
      e.available = sqlite3_column_int(s.handle, 6) != 0;
      e.remaining_endurance_s = sqlite3_column_double(s.handle, 7);
      e.sorties = sqlite3_column_int(s.handle, 8);
      e.flown_total_s = sqlite3_column_double(s.handle, 9);
      index[u.uav_id] = out.size();
      out.push_back(e);
    }
  }
  Statement s(db_.get(), "SELECT uav_id, sensor FROM uav_sensor;", path_);
  while (sqlite3_step(s.handle) == SQLITE_ROW) {
    const auto it = index.find(sqlite3_column_int(s.handle, 0));
    const std::string sensor = text_column(s.handle, 1);
    if (it != index.end() && !sensor.empty()) out[it->second].uav.sensors.insert(sensor);
  }
  return out;
}

void FleetDatabase::require_uav(std::uint16_t uav_id) const {
  Statement s(db_.get(), "SELECT 1 FROM uav WHERE uav_id = ?1;", path_);
  sqlite3_bind_int(s.handle, 1, uav_id);
  if (sqlite3_step(s.handle) != SQLITE_ROW) {
    throw ConfigError(path_ + ": no UAV " + std::to_string(uav_id) + " in the fleet database");
  }
}

void FleetDatabase::record_sorties(const std::vector<Sortie>& sorties) {
  transaction([&] {
    for (const Sortie& o : sorties) {
      if (!(o.flown_s >= 0.0) || !std::isfinite(o.flown_s)) {
        throw ConfigError(path_ + ": sortie of UAV " + std::to_string(o.uav_id) +
                          ": flown time must be finite and >= 0");
      }
      require_uav(o.uav_id);
      {
        Statement s(db_.get(),
                    "INSERT INTO sortie (uav_id, mission_id, recorded, flown_s, outcome) "
                    "VALUES (?1, ?2, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'), ?3, ?4);",
                    path_);
        sqlite3_bind_int(s.handle, 1, o.uav_id);
        sqlite3_bind_int64(s.handle, 2, o.mission_id);
        sqlite3_bind_double(s.handle, 3, o.flown_s);
        sqlite3_bind_text(s.handle, 4, o.outcome.c_str(), -1, SQLITE_TRANSIENT);
        if (sqlite3_step(s.handle) != SQLITE_DONE) {
          throw ConfigError(path_ + ": cannot record a sortie of UAV " + std::to_string(o.uav_id) +
                            ": " + sqlite3_errmsg(db_.get()));
        }
      }
      Statement s(db_.get(),
                  "UPDATE uav SET remaining_endurance_s = MAX(0, remaining_endurance_s - ?2) "
                  "WHERE uav_id = ?1;",
                  path_);
      sqlite3_bind_int(s.handle, 1, o.uav_id);
      sqlite3_bind_double(s.handle, 2, o.flown_s);
      if (sqlite3_step(s.handle) != SQLITE_DONE) {
        throw ConfigError(path_ + ": cannot update UAV " + std::to_string(o.uav_id) + ": " +
                          sqlite3_errmsg(db_.get()));
      }
    }
  });
}

std::vector<Sortie> FleetDatabase::sorties(std::uint16_t uav_id) const {
  std::vector<Sortie> out;
  Statement s(db_.get(),
              "SELECT uav_id, mission_id, flown_s, outcome FROM sortie WHERE uav_id = ?1 "
              "ORDER BY sortie_id;",
              path_);
  sqlite3_bind_int(s.handle, 1, uav_id);
  while (sqlite3_step(s.handle) == SQLITE_ROW) {
    Sortie o;
    o.uav_id = static_cast<std::uint16_t>(sqlite3_column_int(s.handle, 0));
    o.mission_id = static_cast<std::uint32_t>(sqlite3_column_int64(s.handle, 1));
    o.flown_s = sqlite3_column_double(s.handle, 2);
    o.outcome = text_column(s.handle, 3);
    out.push_back(o);
  }
  return out;
}

void FleetDatabase::set_available(std::uint16_t uav_id, bool available) {
  transaction([&] {
    require_uav(uav_id);
    Statement s(db_.get(), "UPDATE uav SET available = ?2 WHERE uav_id = ?1;", path_);
    sqlite3_bind_int(s.handle, 1, uav_id);
    sqlite3_bind_int(s.handle, 2, available ? 1 : 0);
    sqlite3_step(s.handle);
  });
}

void FleetDatabase::recharge(std::uint16_t uav_id) {
  transaction([&] {
    require_uav(uav_id);
    Statement s(db_.get(),
                "UPDATE uav SET remaining_endurance_s = flight_duration_s WHERE uav_id = ?1;",
                path_);
    sqlite3_bind_int(s.handle, 1, uav_id);
    sqlite3_step(s.handle);
  });
}

std::string format_fleet_status(const std::vector<FleetEntry>& fleet) {
  std::ostringstream out;
  char buf[320];
  std::snprintf(buf, sizeof buf, "%6s  %-20s %9s %11s %8s %8s %9s %12s %7s %10s  %s\n", "uav_id",
                "model", "speed[m/s]", "flight[s]", "load[kg]", "rad[m]", "available",
                "remaining[s]", "sorties", "flown[s]", "sensors");
  out << buf;
  for (const FleetEntry& e : fleet) {
    const UavCapabilities& u = e.uav;
    std::string sensors;
    for (const auto& s : u.sensors) sensors += (sensors.empty() ? "" : ";") + s;
    std::snprintf(buf, sizeof buf,
                  "%6u  %-20s %9.2f %11.1f %8.2f %8.2f %9s %12.1f %7d %10.1f  %s\n", u.uav_id,
                  u.model.substr(0, 20).c_str(), u.max_speed_m_s, u.flight_duration_s, u.payload_kg,
                  u.body_radius_m, e.available ? "yes" : "no", e.remaining_endurance_s, e.sorties,
                  e.flown_total_s, sensors.c_str());
    out << buf;
  }
  return out.str();
}

}  // namespace swarm::groundstation
