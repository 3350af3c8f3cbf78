// Counts of the samples a process writes and receives, per topic.
//
// Every Reader and Writer of this layer adds to the ledger of its
// Participant, so a process can report what it sent and received without
// instrumenting each call site. "Received" counts every sample DDS handed to
// the process (valid or rejected, for this process or not): what the process
// paid for. Bytes are the sample's in-memory payload (the struct plus the
// contents of its sequences), a close and machine-independent stand-in for
// the serialized size; they are not wire bytes (no RTPS headers, no
// retransmissions).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common.h"
#include "gs.h"
#include "sim.h"
#include "swarm.h"
#include "swarm/common/process_usage.hpp"

namespace swarm::dds {

enum class TrafficDirection { kOut, kIn };

// One topic's count in one direction. Updated from the node's threads and
// Cyclone's; relaxed atomics are enough for totals read at the end.
struct TrafficCount {
  std::atomic<uint64_t> samples{0};
  std::atomic<uint64_t> bytes{0};
  void add(uint64_t sample_bytes) {
    samples.fetch_add(1, std::memory_order_relaxed);
    bytes.fetch_add(sample_bytes, std::memory_order_relaxed);
  }
};

class TrafficLedger {
 public:
  // The counter of (topic, direction); its address stays valid for the
  // ledger's lifetime. Thread-safe.
  TrafficCount& count(const std::string& topic, TrafficDirection direction);
  // Every counter with at least one sample, sorted by topic then direction
  // ("out", "in").
  std::vector<TopicUsage> snapshot() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, TrafficDirection>, TrafficCount> counts_;
};

const char* to_string(TrafficDirection direction);  // "out", "in"

// Writes this process's usage (process_usage.hpp) with the ledger's topics
// to `path`; logs and returns false on failure (the end of a run reports,
// it does not throw).
bool write_usage_report(const std::string& path, const std::string& process,
                        std::chrono::steady_clock::time_point started, const TrafficLedger& ledger,
                        std::vector<StageUsage> stages = {});

// In-memory payload of a sample (see the header comment).
template <class T>
uint64_t payload_bytes(const T&) {
  return sizeof(T);
}
template <class S>
uint64_t sequence_bytes(const S& seq) {
  return static_cast<uint64_t>(seq._length) * sizeof(*seq._buffer);
}
inline uint64_t payload_bytes(const swarm_msgs_Trajectory& t) {
  return sizeof(t) + sequence_bytes(t.control_points);
}
inline uint64_t payload_bytes(const swarm_msgs_DepthImage& d) {
  return sizeof(d) + sequence_bytes(d.depth_mm);
}
inline uint64_t payload_bytes(const swarm_msgs_Mission& m) {
  return sizeof(m) + sequence_bytes(m.waypoints) + sequence_bytes(m.formation.slots);
}
inline uint64_t payload_bytes(const swarm_msgs_Clock& c) {
  return sizeof(c) + sequence_bytes(c.live);
}
inline uint64_t payload_bytes(const swarm_msgs_Actuators& a) {
  return sizeof(a) + sequence_bytes(a.rotor_speeds);
}

}  // namespace swarm::dds
