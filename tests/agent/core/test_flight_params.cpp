// The shipped YAML files of config/agent load with the typed readers.
#include <gtest/gtest.h>

#include "swarm/agent/flight_params.hpp"

namespace swarm::agent {
namespace {

const std::string kConfigDir = std::string(SWARM_SOURCE_DIR) + "/config/agent/";

TEST(AgentFlightParams, ShippedFileLoadsAndMatchesDefaults) {
  const AgentFlightParams p = AgentFlightParams::load_file(kConfigDir + "flight.yaml");
  const AgentFlightParams defaults;
  EXPECT_EQ(p.controller.position_gain, defaults.controller.position_gain);
  EXPECT_EQ(p.controller.attitude_gain, defaults.controller.attitude_gain);
  EXPECT_DOUBLE_EQ(p.time_allocation.max_speed_mps, defaults.time_allocation.max_speed_mps);
  EXPECT_EQ(p.time_allocation.samples_per_segment, defaults.time_allocation.samples_per_segment);
  EXPECT_DOUBLE_EQ(p.formation_frame.heading_time_constant_s,
                   defaults.formation_frame.heading_time_constant_s);
  EXPECT_DOUBLE_EQ(p.estimator.gps_position_std_m, defaults.estimator.gps_position_std_m);
}

TEST(AgentFlightParams, UnknownSectionOrKeyIsRejected) {
  AgentFlightParams p;
  EXPECT_THROW(p.load(ConfigNode::from_string("controler: {}\n", "t")), ConfigError);
  EXPECT_THROW(p.load(ConfigNode::from_string("estimator: {gps_std_m: 1}\n", "t")), ConfigError);
  try {
    p.load(ConfigNode::from_string("controller:\n  max_tilt_rad: 3.0\n", "flight.yaml"));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.max_tilt_rad"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarm::agent
