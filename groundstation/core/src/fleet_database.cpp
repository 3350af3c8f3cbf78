#include "swarm/groundstation/fleet_database.hpp"

#include <sqlite3.h>

#include <map>

#include "swarm/common/config.hpp"

namespace swarm::groundstation {
namespace {

constexpr int kSchemaVersion = 1;

constexpr const char* kSchemaSql = R"sql(
CREATE TABLE IF NOT EXISTS uav (
  uav_id            INTEGER PRIMARY KEY CHECK (uav_id BETWEEN 1 AND 65535),
  model             TEXT    NOT NULL,
  max_speed_m_s     REAL    NOT NULL CHECK (max_speed_m_s > 0),
  flight_duration_s REAL    NOT NULL CHECK (flight_duration_s > 0),
  payload_kg        REAL    NOT NULL CHECK (payload_kg >= 0),
  body_radius_m     REAL    NOT NULL CHECK (body_radius_m > 0));
CREATE TABLE IF NOT EXISTS uav_sensor (
  uav_id INTEGER NOT NULL REFERENCES uav(uav_id) ON DELETE CASCADE,
  sensor TEXT    NOT NULL,
  PRIMARY KEY (uav_id, sensor));
PRAGMA user_version = 1;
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

}  // namespace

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
  execute("PRAGMA foreign_keys = ON;");
  int version = 0;
  {
    Statement s(db_.get(), "PRAGMA user_version;", path_);
    if (sqlite3_step(s.handle) == SQLITE_ROW) version = sqlite3_column_int(s.handle, 0);
  }
  if (version == 0) {
    execute(kSchemaSql);
  } else if (version != kSchemaVersion) {
    throw ConfigError(path + ": fleet database schema version " + std::to_string(version) +
                      " is not the supported version " + std::to_string(kSchemaVersion));
  }
}

void FleetDatabase::execute(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    throw ConfigError(path_ + ": fleet database error: " + text);
  }
}

void FleetDatabase::insert(const UavCapabilities& uav, bool replace) {
  const std::string error = capability_error(uav);
  if (!error.empty()) {
    throw ConfigError(path_ + ": UAV " + std::to_string(uav.uav_id) + ": " + error);
  }
  if (replace) {
    Statement del(db_.get(), "DELETE FROM uav WHERE uav_id = ?1;", path_);
    sqlite3_bind_int(del.handle, 1, uav.uav_id);
    sqlite3_step(del.handle);
  }
  {
    Statement s(db_.get(),
                "INSERT INTO uav (uav_id, model, max_speed_m_s, flight_duration_s, payload_kg, "
                "body_radius_m) VALUES (?1, ?2, ?3, ?4, ?5, ?6);",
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
  execute("BEGIN IMMEDIATE;");
  try {
    for (const auto& uav : fleet) insert(uav, replace);
  } catch (...) {
    execute("ROLLBACK;");
    throw;
  }
  execute("COMMIT;");
}

bool FleetDatabase::remove(std::uint16_t uav_id) {
  Statement s(db_.get(), "DELETE FROM uav WHERE uav_id = ?1;", path_);
  sqlite3_bind_int(s.handle, 1, uav_id);
  sqlite3_step(s.handle);
  return sqlite3_changes(db_.get()) > 0;
}

std::vector<UavCapabilities> FleetDatabase::list() const {
  std::vector<UavCapabilities> out;
  std::map<int, std::size_t> index;
  {
    Statement s(db_.get(),
                "SELECT uav_id, model, max_speed_m_s, flight_duration_s, payload_kg, "
                "body_radius_m FROM uav ORDER BY uav_id;",
                path_);
    while (sqlite3_step(s.handle) == SQLITE_ROW) {
      UavCapabilities u;
      u.uav_id = static_cast<std::uint16_t>(sqlite3_column_int(s.handle, 0));
      const unsigned char* model = sqlite3_column_text(s.handle, 1);
      u.model = model ? reinterpret_cast<const char*>(model) : "";
      u.max_speed_m_s = sqlite3_column_double(s.handle, 2);
      u.flight_duration_s = sqlite3_column_double(s.handle, 3);
      u.payload_kg = sqlite3_column_double(s.handle, 4);
      u.body_radius_m = sqlite3_column_double(s.handle, 5);
      index[u.uav_id] = out.size();
      out.push_back(u);
    }
  }
  Statement s(db_.get(), "SELECT uav_id, sensor FROM uav_sensor;", path_);
  while (sqlite3_step(s.handle) == SQLITE_ROW) {
    const auto it = index.find(sqlite3_column_int(s.handle, 0));
    const unsigned char* sensor = sqlite3_column_text(s.handle, 1);
    if (it != index.end() && sensor) {
      out[it->second].sensors.insert(reinterpret_cast<const char*>(sensor));
    }
  }
  return out;
}

}  // namespace swarm::groundstation
