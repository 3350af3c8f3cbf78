// The direction of a liveliness report: sure only when its counts describe
// one writer's change (Cyclone merges the changes of several writers).
#include <gtest/gtest.h>

#include "swarm/dds/status_listener.hpp"

namespace swarm::dds {
namespace {

std::optional<bool> direction(int32_t alive_change, int32_t not_alive_change) {
  return LivelinessReport{7, alive_change, not_alive_change, 0}.alive();
}

TEST(LivelinessReport, OneWriterChanges) {
  EXPECT_EQ(direction(1, 0), true);    // new writer asserts liveliness
  EXPECT_EQ(direction(1, -1), true);   // regained
  EXPECT_EQ(direction(-1, 1), false);  // lease expired
  EXPECT_EQ(direction(-1, 0), false);  // went away alive
  EXPECT_EQ(direction(0, -1), false);  // went away not alive
}

TEST(LivelinessReport, MergedChangesHaveNoDirection) {
  EXPECT_EQ(direction(-2, 2), std::nullopt);  // two leases expired together
  EXPECT_EQ(direction(0, 1), std::nullopt);   // one lost, one new
  EXPECT_EQ(direction(2, 0), std::nullopt);
  EXPECT_EQ(direction(0, 0), std::nullopt);
  EXPECT_EQ(direction(-1, 2), std::nullopt);
}

}  // namespace
}  // namespace swarm::dds
