#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "swarm/console/params.hpp"

namespace swarm::console {
namespace {

// A web root holding an index.html, removed at the end of the test.
class ConsoleParamsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("console-params-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(root_);
    std::ofstream(root_ / "index.html") << "<html></html>";
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  ConsoleParams params() const {
    ConsoleParams p;
    p.web_root = root_.string();
    return p;
  }
  std::filesystem::path root_;
};

std::string error_of(const ConsoleParams& p) {
  try {
    p.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST_F(ConsoleParamsTest, DefaultsAreValidOnLoopback) {
  const ConsoleParams p = params();
  EXPECT_EQ(p.bind_address, "127.0.0.1");
  EXPECT_EQ(error_of(p), "");
}

TEST_F(ConsoleParamsTest, OffLoopbackNeedsAToken) {
  ConsoleParams p = params();
  p.bind_address = "0.0.0.0";
  EXPECT_NE(error_of(p).find("access_token"), std::string::npos) << error_of(p);
  p.access_token = "0123456789abcdef";
  EXPECT_EQ(error_of(p), "");
}

TEST_F(ConsoleParamsTest, TokenLengthAndCharacters) {
  ConsoleParams p = params();
  p.access_token = "0123456789abcde";  // one short
  EXPECT_NE(error_of(p).find("at least 16"), std::string::npos) << error_of(p);
  p.access_token = "0123456789abcde&";
  EXPECT_NE(error_of(p).find("characters"), std::string::npos) << error_of(p);
}

TEST_F(ConsoleParamsTest, AddressMustBeDottedQuad) {
  ConsoleParams p = params();
  p.bind_address = "localhost";
  EXPECT_NE(error_of(p).find("'localhost' is not a dotted-quad"), std::string::npos) << error_of(p);
}

TEST_F(ConsoleParamsTest, WebRootMustHoldThePage) {
  ConsoleParams p = params();
  std::filesystem::remove(root_ / "index.html");
  EXPECT_NE(error_of(p).find("holds no index.html"), std::string::npos) << error_of(p);
  p.web_root = "";
  EXPECT_NE(error_of(p).find("web_root is not set"), std::string::npos) << error_of(p);
}

TEST_F(ConsoleParamsTest, LoadsYamlWithTheMonitorSection) {
  ConsoleParams p = params();
  p.load(
      ConfigNode::from_string("port: 0\npush_period_s: 0.2\ntrail_points: 10\nlink_window_s: 30\n"
                              "monitor: {heartbeat_lost_s: 2.5}\n",
                              "console.yaml"));
  EXPECT_EQ(p.port, 0);
  EXPECT_DOUBLE_EQ(p.link_window_s, 30.0);
  EXPECT_DOUBLE_EQ(p.push_period_s, 0.2);
  EXPECT_EQ(p.trail_points, 10);
  EXPECT_DOUBLE_EQ(p.monitor.heartbeat_lost_s, 2.5);
  EXPECT_EQ(error_of(p), "");
}

TEST_F(ConsoleParamsTest, LoadsTheExploredLayerSection) {
  ConsoleParams p = params();
  p.load(ConfigNode::from_string(
      "explored: {enabled: false, period_s: 2.5, max_cells_per_push: 50, max_cells: 900, "
      "min_z_m: 1.0, max_z_m: 6.0}\n",
      "console.yaml"));
  EXPECT_FALSE(p.explored.enabled);
  EXPECT_DOUBLE_EQ(p.explored.period_s, 2.5);
  EXPECT_EQ(p.explored.max_cells_per_push, 50);
  EXPECT_EQ(p.explored.max_cells, 900);
  EXPECT_DOUBLE_EQ(p.explored.min_z_m, 1.0);
  EXPECT_DOUBLE_EQ(p.explored.max_z_m, 6.0);
  EXPECT_EQ(error_of(p), "");
  // Set in code past the loader: validate() still refuses it.
  p.explored.min_z_m = 7.0;
  EXPECT_NE(error_of(p).find("explored.min_z_m (7 m) must be below explored.max_z_m (6 m)"),
            std::string::npos)
      << error_of(p);
}

TEST_F(ConsoleParamsTest, YamlErrorsNameTheKey) {
  auto load_error = [&](const std::string& yaml) {
    ConsoleParams p = params();
    try {
      p.load(ConfigNode::from_string(yaml, "console.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(load_error("prot: 80\n").find("prot"), std::string::npos);
  EXPECT_NE(load_error("port: 70000\n").find("'port'"), std::string::npos);
  EXPECT_NE(load_error("push_period_s: 0\n").find("'push_period_s'"), std::string::npos);
  EXPECT_NE(load_error("link_window_s: 0.1\n").find("'link_window_s'"), std::string::npos);
  EXPECT_NE(load_error("explored: {period_s: 0}\n").find("explored.period_s"), std::string::npos)
      << load_error("explored: {period_s: 0}\n");
  EXPECT_NE(load_error("explored: {max_cells_per_push: 0}\n").find("explored.max_cells_per_push"),
            std::string::npos);
  EXPECT_NE(load_error("explored: {max_cels: 10}\n").find("max_cels"), std::string::npos);
  EXPECT_NE(load_error("explored: {min_z_m: 2, max_z_m: 1}\n").find("explored.min_z_m"),
            std::string::npos)
      << load_error("explored: {min_z_m: 2, max_z_m: 1}\n");
  EXPECT_NE(load_error("monitor: {heartbeat_lost_s: -1}\n").find("monitor.heartbeat_lost_s"),
            std::string::npos)
      << load_error("monitor: {heartbeat_lost_s: -1}\n");
}

}  // namespace
}  // namespace swarm::console
