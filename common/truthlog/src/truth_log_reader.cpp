#include <filesystem>
#include <functional>

#include "csv_fields.hpp"
#include "swarm/truthlog/truth_log.hpp"

namespace swarm::truthlog {
namespace {

constexpr std::size_t kStateColumns = 18;
constexpr std::size_t kEventColumns = 9;

// Walks one file's rows, checking the version line and the column count, and
// hands each row's fields to `parse_row`; errors name file and line.
class RowReader {
 public:
  RowReader(const std::filesystem::path& path, const std::string& table, std::size_t columns)
      : path_(path.string()), in_(path), columns_(columns) {
    if (!in_) throw TruthLogError(path_ + ": cannot open truth log file");
    std::string line;
    const std::string version = "# swarm-truthlog v1 " + table;
    if (!next_line(line) || line != version) fail("expected first line '" + version + "'");
    if (!next_line(line)) fail("missing column header line");
  }

  void for_each_row(const std::function<void(const std::vector<std::string>&)>& parse_row) {
    std::string line;
    while (next_line(line)) {
      if (line.empty()) continue;
      auto fields = csv::split(line);
      if (!fields) fail("unbalanced quote");
      if (fields->size() != columns_) {
        fail("expected " + std::to_string(columns_) + " fields, got " +
             std::to_string(fields->size()));
      }
      parse_row(*fields);
    }
  }

  double number(const std::string& field, const char* column) {
    auto v = csv::parse_double(field);
    if (!v) fail(std::string("column '") + column + "' is not a number: '" + field + "'");
    return *v;
  }

  long long integer(const std::string& field, const char* column, long long lo, long long hi) {
    auto v = csv::parse_int(field);
    if (!v || *v < lo || *v > hi) {
      fail(std::string("column '") + column + "' must be an integer in [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "], got '" + field + "'");
    }
    return *v;
  }

  bool flag(const std::string& field, const char* column) {
    return integer(field, column, 0, 1) == 1;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw TruthLogError(path_ + ":" + std::to_string(line_number_) + ": " + what);
  }

 private:
  bool next_line(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }

  std::string path_;
  std::ifstream in_;
  std::size_t columns_;
  int line_number_ = 0;
};

constexpr long long kMaxUavId = 65535;
constexpr long long kMaxIndex = 2147483647;

}  // namespace

TruthLog read_truth_log(const std::string& directory) {
  TruthLog log;
  const std::filesystem::path dir(directory);

  RowReader states(dir / kStatesFileName, "states", kStateColumns);
  states.for_each_row([&](const std::vector<std::string>& f) {
    StateRecord r;
    r.time = states.number(f[0], "time");
    r.uav_id = static_cast<uint16_t>(states.integer(f[1], "uav_id", 0, kMaxUavId));
    r.position = {states.number(f[2], "px"), states.number(f[3], "py"), states.number(f[4], "pz")};
    r.velocity = {states.number(f[5], "vx"), states.number(f[6], "vy"), states.number(f[7], "vz")};
    r.orientation = Eigen::Quaterniond(states.number(f[8], "qw"), states.number(f[9], "qx"),
                                       states.number(f[10], "qy"), states.number(f[11], "qz"));
    r.angular_velocity_body = {states.number(f[12], "wx"), states.number(f[13], "wy"),
                               states.number(f[14], "wz")};
    r.landed = states.flag(f[15], "landed");
    r.crashed = states.flag(f[16], "crashed");
    r.failsafe = states.flag(f[17], "failsafe");
    log.states.push_back(r);
  });

  RowReader events(dir / kEventsFileName, "events", kEventColumns);
  events.for_each_row([&](const std::vector<std::string>& f) {
    EventRecord r;
    r.time = events.number(f[0], "time");
    r.kind = f[1];
    if (r.kind.empty()) events.fail("column 'kind' is empty");
    r.uav_id = static_cast<uint16_t>(events.integer(f[2], "uav_id", 0, kMaxUavId));
    r.other_uav_id = static_cast<int>(events.integer(f[3], "other_uav_id", -1, kMaxUavId));
    r.obstacle_index = static_cast<int>(events.integer(f[4], "obstacle_index", -1, kMaxIndex));
    r.position = {events.number(f[5], "px"), events.number(f[6], "py"), events.number(f[7], "pz")};
    r.detail = f[8];
    log.events.push_back(r);
  });
  return log;
}

}  // namespace swarm::truthlog
