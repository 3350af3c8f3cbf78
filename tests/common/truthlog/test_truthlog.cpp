#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "swarm/truthlog/truth_log.hpp"

namespace swarm::truthlog {
namespace {

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("swarm_truthlog_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

TEST(TruthLog, RoundTripIsExact) {
  const std::string dir = temp_dir("roundtrip");
  std::vector<StateRecord> states;
  for (int i = 0; i < 50; ++i) {
    StateRecord s;
    s.time = i / 3.0;
    s.uav_id = static_cast<uint16_t>(i % 5 + 1);
    s.position = {1.0 / 7.0 * i, -1e-300, 123456.789012345678};
    s.velocity = {std::numeric_limits<double>::min(), -0.0, 2.5e17};
    s.orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    s.angular_velocity_body = {0.1, -0.2, 1.0 / 3.0};
    s.landed = i % 2 == 0;
    s.crashed = i % 3 == 0;
    s.failsafe = i % 5 == 0;
    states.push_back(s);
  }
  EventRecord with_quotes;
  with_quotes.time = 12.345;
  with_quotes.kind = "collision_uav";
  with_quotes.uav_id = 2;
  with_quotes.other_uav_id = 65535;
  with_quotes.position = {1, 2, 3};
  with_quotes.detail = "centre distance 0.5 m, \"close\"";
  EventRecord plain;
  plain.kind = "spawned";
  plain.obstacle_index = 109;
  {
    TruthLogWriter writer(dir);
    for (const StateRecord& s : states) ASSERT_TRUE(writer.write_state(s));
    ASSERT_TRUE(writer.write_event(with_quotes));
    ASSERT_TRUE(writer.write_event(plain));
  }
  const TruthLog log = read_truth_log(dir);
  ASSERT_EQ(log.states.size(), states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    const StateRecord& a = states[i];
    const StateRecord& b = log.states[i];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.uav_id, b.uav_id);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
    EXPECT_EQ(a.angular_velocity_body, b.angular_velocity_body);
    EXPECT_EQ(a.landed, b.landed);
    EXPECT_EQ(a.crashed, b.crashed);
    EXPECT_EQ(a.failsafe, b.failsafe);
  }
  ASSERT_EQ(log.events.size(), 2u);
  EXPECT_EQ(log.events[0].detail, with_quotes.detail);
  EXPECT_EQ(log.events[0].kind, "collision_uav");
  EXPECT_EQ(log.events[0].other_uav_id, 65535);
  EXPECT_EQ(log.events[0].time, 12.345);
  EXPECT_EQ(log.events[1].obstacle_index, 109);
  EXPECT_EQ(log.events[1].other_uav_id, -1);
  std::filesystem::remove_all(dir);
}

TEST(TruthLog, MalformedRowNamesFileAndLine) {
  const std::string dir = temp_dir("malformed");
  { TruthLogWriter writer(dir); }
  {
    std::ofstream states(std::filesystem::path(dir) / kStatesFileName, std::ios::app);
    states << "0.5,1,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n";
    states << "0.6,1,abc,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0\n";
  }
  try {
    read_truth_log(dir);
    FAIL() << "a malformed number must be rejected";
  } catch (const TruthLogError& e) {
    EXPECT_NE(std::string(e.what()).find("states.csv:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("px"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_truth_log(dir + "_missing"), TruthLogError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarm::truthlog
