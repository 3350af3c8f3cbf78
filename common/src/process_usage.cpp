#include "swarm/common/process_usage.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <fstream>
#include <limits>

#include "swarm/common/config.hpp"

namespace swarm {
namespace {

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; }

// Counts are written as integers and read back as doubles (exact below
// 2^53), since the configuration reader has no 64-bit integer type.
constexpr double kMaxCount = 9.0e15;

}  // namespace

uint64_t ProcessUsage::samples(const std::string& direction) const {
  uint64_t n = 0;
  for (const TopicUsage& t : topics)
    if (t.direction == direction) n += t.samples;
  return n;
}

uint64_t ProcessUsage::bytes(const std::string& direction) const {
  uint64_t n = 0;
  for (const TopicUsage& t : topics)
    if (t.direction == direction) n += t.bytes;
  return n;
}

ProcessUsage measure_process_usage(const std::string& process,
                                   std::chrono::steady_clock::time_point started) {
  ProcessUsage u;
  u.process = process;
  u.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  rusage r{};
  if (getrusage(RUSAGE_SELF, &r) == 0) {
    u.cpu_user_s = seconds(r.ru_utime);
    u.cpu_sys_s = seconds(r.ru_stime);
    u.max_rss_kb = static_cast<uint64_t>(r.ru_maxrss);  // KiB on Linux
  }
  return u;
}

bool write_process_usage(const std::string& path, const ProcessUsage& usage, std::string* error) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) {
      if (error) *error = "cannot write '" + tmp + "'";
      return false;
    }
    out << "process: " << usage.process << "\n";
    out.precision(6);
    out << std::fixed;
    out << "wall_s: " << usage.wall_s << "\n";
    out << "cpu_user_s: " << usage.cpu_user_s << "\n";
    out << "cpu_sys_s: " << usage.cpu_sys_s << "\n";
    out << "max_rss_kb: " << usage.max_rss_kb << "\n";
    out << "topics:" << (usage.topics.empty() ? " []" : "") << "\n";
    for (const TopicUsage& t : usage.topics) {
      out << "  - {topic: " << t.topic << ", direction: " << t.direction
          << ", samples: " << t.samples << ", bytes: " << t.bytes << "}\n";
    }
    if (!usage.stages.empty()) out << "stages:\n";
    for (const StageUsage& st : usage.stages)
      out << "  - {stage: " << st.stage << ", wall_s: " << st.wall_s << "}\n";
    if (!out.flush()) {
      if (error) *error = "cannot write '" + tmp + "'";
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    if (error) *error = "cannot rename '" + tmp + "' to '" + path + "'";
    return false;
  }
  return true;
}

ProcessUsage read_process_usage(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  ProcessUsage u;
  root.require("process", u.process);
  const Bounds<double> non_negative{0.0, std::numeric_limits<double>::max()};
  root.require("wall_s", u.wall_s, non_negative);
  root.require("cpu_user_s", u.cpu_user_s, non_negative);
  root.require("cpu_sys_s", u.cpu_sys_s, non_negative);
  double rss = 0.0;
  root.read("max_rss_kb", rss, Bounds<double>{0.0, kMaxCount});
  u.max_rss_kb = static_cast<uint64_t>(rss);
  for (const ConfigNode& t : root.child_list("topics")) {
    TopicUsage row;
    t.require("topic", row.topic);
    t.require("direction", row.direction);
    if (row.direction != "in" && row.direction != "out")
      t.fail("direction", "must be 'in' or 'out', got '" + row.direction + "'");
    double samples = 0.0, bytes = 0.0;
    t.require("samples", samples, Bounds<double>{0.0, kMaxCount});
    t.require("bytes", bytes, Bounds<double>{0.0, kMaxCount});
    row.samples = static_cast<uint64_t>(samples);
    row.bytes = static_cast<uint64_t>(bytes);
    t.reject_unknown_keys();
    u.topics.push_back(std::move(row));
  }
  for (const ConfigNode& st : root.child_list("stages")) {
    StageUsage row;
    st.require("stage", row.stage);
    st.require("wall_s", row.wall_s, non_negative);
    st.reject_unknown_keys();
    u.stages.push_back(std::move(row));
  }
  root.reject_unknown_keys();
  return u;
}

}  // namespace swarm
