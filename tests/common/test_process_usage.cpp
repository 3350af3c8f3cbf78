// The per-process usage file: what a process writes at the end of a run is
// what swarm-eval reads back, and a damaged file is an error naming it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "swarm/common/config.hpp"
#include "swarm/common/process_usage.hpp"
#include "swarm/common/stage_clock.hpp"

namespace swarm {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "-" + std::to_string(::getpid()) + ".yaml"))
      .string();
}

TEST(ProcessUsage, WriteThenReadGivesTheSameFigures) {
  ProcessUsage u;
  u.process = "agent-3";
  u.wall_s = 71.25;
  u.cpu_user_s = 20.5;
  u.cpu_sys_s = 9.75;
  u.max_rss_kb = 81234;
  // A count above 2^32 must survive the round trip.
  u.topics = {{"sim/depth", "in", 3001, 5'000'000'123ULL},
              {"sim/state", "in", 20011, 2881584},
              {"sim/actuators", "out", 20000, 1280000}};
  u.stages = {{"wait", 40.5}, {"perception", 12.25}};
  const std::string path = temp_path("usage-roundtrip");
  std::string error;
  ASSERT_TRUE(write_process_usage(path, u, &error)) << error;
  const ProcessUsage r = read_process_usage(path);
  EXPECT_EQ(r.process, "agent-3");
  EXPECT_DOUBLE_EQ(r.wall_s, 71.25);
  EXPECT_DOUBLE_EQ(r.cpu_s(), 30.25);
  EXPECT_EQ(r.max_rss_kb, 81234u);
  ASSERT_EQ(r.topics.size(), 3u);
  EXPECT_EQ(r.topics[0].topic, "sim/depth");
  EXPECT_EQ(r.topics[0].bytes, 5'000'000'123ULL);
  EXPECT_EQ(r.samples("in"), 23012u);
  EXPECT_EQ(r.samples("out"), 20000u);
  EXPECT_EQ(r.bytes("out"), 1280000u);
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_EQ(r.stages[1].stage, "perception");
  EXPECT_DOUBLE_EQ(r.stages[1].wall_s, 12.25);
  std::filesystem::remove(path);
}

TEST(ProcessUsage, ThisProcessHasUsedCpu) {
  const auto started = std::chrono::steady_clock::now();
  volatile double sink = 0.0;
  for (int i = 0; i < 2'000'000; ++i) sink = sink + 1e-9 * i;
  const ProcessUsage u = measure_process_usage("test", started);
  EXPECT_GT(u.cpu_s(), 0.0);
  EXPECT_GT(u.max_rss_kb, 0u);
  EXPECT_GE(u.wall_s, 0.0);
}

TEST(ProcessUsage, MalformedFilesAreErrorsNamingFileAndKey) {
  const std::string path = temp_path("usage-bad");
  struct Case {
    const char* text;
    const char* expect;  // in the message
  };
  for (const Case& c : {
           Case{"process: x\nwall_s: 1\ncpu_user_s: -1\ncpu_sys_s: 0\ntopics: []\n", "cpu_user_s"},
           Case{"process: x\nwall_s: 1\ncpu_user_s: 1\ntopics: []\n", "cpu_sys_s"},
           Case{"process: x\nwall_s: 1\ncpu_user_s: 1\ncpu_sys_s: 0\ntopics:\n"
                "  - {topic: a, direction: sideways, samples: 1, bytes: 1}\n",
                "direction"},
           Case{"process: x\nwall_s: 1\ncpu_user_s: 1\ncpu_sys_s: 0\ntopics:\n"
                "  - {topic: a, direction: in, samples: lots, bytes: 1}\n",
                "samples"},
           Case{"process: x\nwall_s: 1\ncpu_user_s: 1\ncpu_sys_s: 0\ncpu_idle_s: 3\n",
                "cpu_idle_s"},
       }) {
    {
      std::ofstream out(path);
      out << c.text;
    }
    try {
      read_process_usage(path);
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(c.expect), std::string::npos) << what;
    }
  }
  std::filesystem::remove(path);
}

// Busy-waits `seconds` of wall time (a sleep could oversleep by more than
// the tolerance on a loaded machine; a busy wait is bounded below only).
void spin_for(double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
  }
}

TEST(StageClock, EachStageGetsTheTimeUntilTheNextMark) {
  StageClock clock({"other", "a", "b"});
  const auto began = std::chrono::steady_clock::now();
  clock.enter(1);
  spin_for(0.2);
  clock.enter(2);
  spin_for(0.1);
  clock.attribute(1, 0.04);  // measured inside b, belongs to a
  clock.enter(0);
  const double spent =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  const std::vector<StageUsage> t = clock.totals();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1].stage, "a");
  EXPECT_GE(t[1].wall_s, 0.24);
  EXPECT_GE(t[2].wall_s, 0.06);
  // The attributed time moved, it was not added: a + b is no more than the
  // time spent between the first and the last mark.
  EXPECT_LE(t[1].wall_s + t[2].wall_s, spent);
  clock.restart();
  for (const StageUsage& s : clock.totals()) EXPECT_LT(s.wall_s, 0.24) << s.stage;
}

TEST(StageClock, AnUnknownStageIsIgnoredNotAThrow) {
  StageClock clock({"other", "a"});
  clock.enter(7);
  clock.attribute(9, 1.0);
  clock.enter(1);
  EXPECT_EQ(clock.totals().size(), 2u);
}

}  // namespace
}  // namespace swarm
