#include <gtest/gtest.h>

#include <limits>

#include "swarm/monitor/qos_compat.hpp"

namespace swarm::monitor {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using R = EndpointQos::Reliability;
using D = EndpointQos::Durability;
using L = EndpointQos::Liveliness;

EndpointQos qos(R r, D d, double deadline = kInf, L l = L::kAutomatic, double lease = kInf) {
  EndpointQos q;
  q.reliability = r;
  q.durability = d;
  q.deadline_s = deadline;
  q.liveliness = l;
  q.liveliness_lease_s = lease;
  return q;
}

// The request-offered table of the DDS 1.4 spec (sec. 2.2.3), case by case.
TEST(MonitorQosCompat, ReliabilityOfferMustBeAtLeastTheRequest) {
  EXPECT_TRUE(
      incompatible_policies(qos(R::kReliable, D::kVolatile), qos(R::kBestEffort, D::kVolatile))
          .empty());
  EXPECT_TRUE(
      incompatible_policies(qos(R::kReliable, D::kVolatile), qos(R::kReliable, D::kVolatile))
          .empty());
  EXPECT_EQ(
      incompatible_policies(qos(R::kBestEffort, D::kVolatile), qos(R::kReliable, D::kVolatile)),
      std::vector<std::string>{"RELIABILITY"});
}

TEST(MonitorQosCompat, DurabilityOrderIsVolatileTransientLocalTransientPersistent) {
  const D order[] = {D::kVolatile, D::kTransientLocal, D::kTransient, D::kPersistent};
  for (int o = 0; o < 4; ++o) {
    for (int r = 0; r < 4; ++r) {
      const bool ok =
          incompatible_policies(qos(R::kReliable, order[o]), qos(R::kReliable, order[r])).empty();
      EXPECT_EQ(ok, o >= r) << "offered " << o << " requested " << r;
    }
  }
}

TEST(MonitorQosCompat, DeadlineOfferedMustNotBeLongerThanRequested) {
  EXPECT_TRUE(incompatible_policies(qos(R::kReliable, D::kVolatile, 1.0),
                                    qos(R::kReliable, D::kVolatile, 1.0))
                  .empty());
  EXPECT_TRUE(incompatible_policies(qos(R::kReliable, D::kVolatile, 0.5),
                                    qos(R::kReliable, D::kVolatile, kInf))
                  .empty());
  EXPECT_EQ(incompatible_policies(qos(R::kReliable, D::kVolatile, 2.0),
                                  qos(R::kReliable, D::kVolatile, 1.0)),
            std::vector<std::string>{"DEADLINE"});
  // A writer without deadline cannot satisfy a reader that requests one.
  EXPECT_EQ(incompatible_policies(qos(R::kReliable, D::kVolatile, kInf),
                                  qos(R::kReliable, D::kVolatile, 1.0)),
            std::vector<std::string>{"DEADLINE"});
}

TEST(MonitorQosCompat, LivelinessKindAndLease) {
  const auto w = [](L l, double lease) { return qos(R::kReliable, D::kVolatile, kInf, l, lease); };
  EXPECT_TRUE(incompatible_policies(w(L::kAutomatic, 1.0), w(L::kAutomatic, 1.0)).empty());
  EXPECT_TRUE(incompatible_policies(w(L::kManualByTopic, 1.0), w(L::kAutomatic, 2.0)).empty());
  EXPECT_EQ(incompatible_policies(w(L::kAutomatic, 1.0), w(L::kManualByParticipant, 1.0)),
            std::vector<std::string>{"LIVELINESS"});
  EXPECT_EQ(incompatible_policies(w(L::kAutomatic, 3.0), w(L::kAutomatic, 1.0)),
            std::vector<std::string>{"LIVELINESS"});
}

TEST(MonitorQosCompat, SeveralPoliciesAreAllNamed) {
  const auto out = incompatible_policies(qos(R::kBestEffort, D::kVolatile, 5.0),
                                         qos(R::kReliable, D::kTransientLocal, 1.0));
  EXPECT_EQ(out, (std::vector<std::string>{"RELIABILITY", "DURABILITY", "DEADLINE"}));
}

EndpointInput endpoint(const std::string& guid, const std::string& topic, bool writer,
                       EndpointQos q, const std::string& type = "swarm_msgs::Heartbeat") {
  EndpointInput e;
  e.guid = guid;
  e.participant_guid = "p-" + guid;
  e.topic = topic;
  e.type = type;
  e.is_writer = writer;
  e.qos = q;
  return e;
}

TEST(MonitorQosCompat, FindsEveryIncompatiblePairOnTheSameTopicOnly) {
  const EndpointQos heartbeat = qos(R::kReliable, D::kVolatile, 1.0, L::kAutomatic, 1.0);
  const EndpointQos slow = qos(R::kReliable, D::kVolatile, 5.0, L::kAutomatic, 1.0);
  std::vector<EndpointInput> eps = {
      endpoint("w1", "swarm/heartbeat", true, heartbeat),
      endpoint("w2", "swarm/heartbeat", true, slow),  // offers a 5 s deadline
      endpoint("r1", "swarm/heartbeat", false, heartbeat),
      endpoint("r2", "swarm/heartbeat", false, heartbeat),
      endpoint("r3", "swarm/odometry", false, heartbeat),  // no writer on its topic
      endpoint("r4", "swarm/heartbeat", false, qos(R::kBestEffort, D::kVolatile), "other::Type"),
  };
  const auto mismatches = find_qos_mismatches(eps);
  // w2 fails r1 and r2 on DEADLINE; both writers fail r4 on TYPE.
  ASSERT_EQ(mismatches.size(), 4u);
  int deadline = 0;
  int type = 0;
  for (const QosMismatch& m : mismatches) {
    EXPECT_EQ(m.topic, "swarm/heartbeat");
    if (m.policies == std::vector<std::string>{"DEADLINE"}) {
      ++deadline;
      EXPECT_EQ(m.writer_guid, "w2");
      EXPECT_EQ(m.writer_participant, "p-w2");
    }
    if (m.policies == std::vector<std::string>{"TYPE"}) {
      ++type;
      EXPECT_EQ(m.reader_guid, "r4");
    }
  }
  EXPECT_EQ(deadline, 2);
  EXPECT_EQ(type, 2);
}

TEST(MonitorQosCompat, DescribeNamesThePolicies) {
  EndpointQos q = qos(R::kReliable, D::kTransientLocal, 1.0, L::kAutomatic, 1.0);
  q.history_depth = 4;
  EXPECT_EQ(describe(q),
            "reliable transient-local keep-last 4 deadline 1 s liveliness automatic 1 s");
}

}  // namespace
}  // namespace swarm::monitor
