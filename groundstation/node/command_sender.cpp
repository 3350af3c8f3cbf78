#include "command_sender.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "swarm/dds/convert/command.hpp"
#include "swarm/dds/entities.hpp"

namespace swarm::groundstation {
namespace {

// Poll period of the wait for matched readers and the clock.
constexpr std::chrono::milliseconds kPollPeriod{20};
// Time the writer lives after the write at least, so that agents whose
// readers match late still get the sample (transient-local data lives with
// its writer).
constexpr std::chrono::milliseconds kDeliveryHold{500};
// Then it waits, at most this long, until every matched reader has
// acknowledged the sample: a fixed hold alone lets a command die with its
// writer when one agent's delivery is delayed by a stalled machine [s].
constexpr double kAckTimeoutS = 5.0;

std::string format(const char* fmt, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

}  // namespace

CommandSendResult send_command(const CommandSendOptions& o) {
  dds::Participant participant(o.domain_id);
  dds::Topic<swarm_msgs_Command> topic(participant);
  dds::Topic<swarm_msgs_Clock> clock_topic(participant);
  dds::Writer<swarm_msgs_Command> writer(participant, topic);
  dds::Reader<swarm_msgs_Clock> clock(participant, clock_topic, dds::SampleLimits{});
  // Wait (bounded) for the agents' readers and for the clock, so that the
  // command takes effect a margin after the current simulation time.
  double sim_time = 0.0;
  bool have_clock = false;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (std::chrono::steady_clock::now() < until &&
         (writer.matched_readers() < 1 || !have_clock)) {
    clock.take([&](const swarm_msgs_Clock& c, const dds_sample_info_t&) {
      sim_time = std::max(sim_time, c.sim_time);
      have_clock = true;
    });
    std::this_thread::sleep_for(kPollPeriod);
  }
  CommandSendResult result;
  if (writer.matched_readers() < 1) {
    result.message = format("no agent on domain %u within %.1f s", o.domain_id, o.wait_s);
    return result;
  }
  CommandSample c;
  c.mission_id = o.mission_id;
  c.command = o.command;
  c.issue_time = sim_time;
  c.effective_time = sim_time + o.margin_s;
  c.seq = o.seq;
  if (const dds_return_t rc = writer.write(dds::to_msg(c)); rc < 0) {
    result.message = "write failed: " + dds::retcode_text(rc);
    return result;
  }
  std::this_thread::sleep_for(kDeliveryHold);
  const dds_return_t acked = writer.wait_for_acks(kAckTimeoutS);
  result.delivered = true;
  result.effective_time = c.effective_time;
  result.matched_readers = writer.matched_readers();
  result.message =
      format("%s sent to mission %u (%d readers), effective at t=%.2f s%s", to_string(o.command),
             o.mission_id, result.matched_readers, c.effective_time,
             acked == DDS_RETCODE_OK ? "" : " (not acknowledged by every reader)");
  return result;
}

}  // namespace swarm::groundstation
