#include "swarm/dds/traffic.hpp"

#include <spdlog/spdlog.h>

namespace swarm::dds {

TrafficCount& TrafficLedger::count(const std::string& topic, TrafficDirection direction) {
  const std::lock_guard<std::mutex> lock(mutex_);
  // std::map never moves its elements: the reference stays valid.
  return counts_[{topic, direction}];
}

std::vector<TopicUsage> TrafficLedger::snapshot() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TopicUsage> out;
  for (const auto& [key, c] : counts_) {
    const uint64_t samples = c.samples.load(std::memory_order_relaxed);
    if (samples == 0) continue;
    out.push_back(
        {key.first, to_string(key.second), samples, c.bytes.load(std::memory_order_relaxed)});
  }
  return out;
}

const char* to_string(TrafficDirection direction) {
  return direction == TrafficDirection::kOut ? "out" : "in";
}

bool write_usage_report(const std::string& path, const std::string& process,
                        std::chrono::steady_clock::time_point started, const TrafficLedger& ledger,
                        std::vector<StageUsage> stages) {
  ProcessUsage usage = measure_process_usage(process, started);
  usage.topics = ledger.snapshot();
  usage.stages = std::move(stages);
  std::string error;
  if (!write_process_usage(path, usage, &error)) {
    spdlog::error("{}: usage report not written: {}", process, error);
    return false;
  }
  return true;
}

}  // namespace swarm::dds
