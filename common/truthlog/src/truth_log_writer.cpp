#include <filesystem>

#include "csv_fields.hpp"
#include "swarm/truthlog/truth_log.hpp"

namespace swarm::truthlog {
namespace {

constexpr const char* kStatesHeader =
    "# swarm-truthlog v1 states\n"
    "time,uav_id,px,py,pz,vx,vy,vz,qw,qx,qy,qz,wx,wy,wz,landed,crashed,failsafe\n";
constexpr const char* kEventsHeader =
    "# swarm-truthlog v1 events\n"
    "time,kind,uav_id,other_uav_id,obstacle_index,px,py,pz,detail\n";

void open_with_header(std::ofstream& out, const std::filesystem::path& path, const char* header) {
  out.open(path, std::ios::out | std::ios::trunc);
  if (!out) throw TruthLogError(path.string() + ": cannot create truth log file");
  out << header;
}

void append_vector(std::string& line, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    line.push_back(',');
    csv::append_double(line, v[i]);
  }
}

}  // namespace

TruthLogWriter::TruthLogWriter(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw TruthLogError(directory + ": cannot create truth log directory: " + error.message());
  open_with_header(states_, std::filesystem::path(directory) / kStatesFileName, kStatesHeader);
  open_with_header(events_, std::filesystem::path(directory) / kEventsFileName, kEventsHeader);
}

bool TruthLogWriter::write_state(const StateRecord& r) {
  line_.clear();
  csv::append_double(line_, r.time);
  line_.push_back(',');
  csv::append_int(line_, r.uav_id);
  append_vector(line_, r.position);
  append_vector(line_, r.velocity);
  for (double q : {r.orientation.w(), r.orientation.x(), r.orientation.y(), r.orientation.z()}) {
    line_.push_back(',');
    csv::append_double(line_, q);
  }
  append_vector(line_, r.angular_velocity_body);
  for (bool flag : {r.landed, r.crashed, r.failsafe}) {
    line_.push_back(',');
    line_.push_back(flag ? '1' : '0');
  }
  line_.push_back('\n');
  states_ << line_;
  return static_cast<bool>(states_);
}

bool TruthLogWriter::write_event(const EventRecord& r) {
  line_.clear();
  csv::append_double(line_, r.time);
  line_.push_back(',');
  csv::append_text(line_, r.kind);
  line_.push_back(',');
  csv::append_int(line_, r.uav_id);
  line_.push_back(',');
  csv::append_int(line_, r.other_uav_id);
  line_.push_back(',');
  csv::append_int(line_, r.obstacle_index);
  append_vector(line_, r.position);
  line_.push_back(',');
  csv::append_text(line_, r.detail);
  line_.push_back('\n');
  events_ << line_;
  return static_cast<bool>(events_);
}

bool TruthLogWriter::flush() {
  states_.flush();
  events_.flush();
  return states_ && events_;
}

}  // namespace swarm::truthlog
