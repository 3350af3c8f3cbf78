#include "live_map_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <system_error>
#include <utility>

#include "swarm/dds/convert/map_update.hpp"

namespace swarm::groundstation {
namespace {

// Longest wait of the thread between two looks at its flags (the guard
// condition wakes it at once; this bounds a missed wake-up).
constexpr std::chrono::milliseconds kMaxWaitSlice{200};
// The first refused updates are logged one by one, later ones only counted
// (the summary line has every count).
constexpr std::uint64_t kLoggedRejects = 5;

}  // namespace

LiveMapNode::LiveMapNode(const dds::Participant& participant, std::set<std::uint16_t> uav_ids,
                         const dds::SampleLimits& limits, const exploredmap::ExploredMapParams& map,
                         const LiveMapParams& params, std::string path)
    : path_(std::move(path)),
      topic_(participant),
      reader_(participant, topic_, limits),
      wake_(participant),
      waitset_(participant),
      map_(std::move(uav_ids), map, params) {
  waitset_.attach(reader_);
  waitset_.attach(wake_);
  worker_ = std::thread([this] { work(); });
  spdlog::info(
      "groundstation: keeping the live explored map of swarm/map_update ({}; SIGUSR1 "
      "writes it now)",
      path_);
}

LiveMapNode::~LiveMapNode() { stop_thread(); }

void LiveMapNode::stop_thread() {
  if (!worker_.joinable()) return;
  stop_ = true;
  wake_.trigger();
  worker_.join();
}

void LiveMapNode::request_write() {
  write_requested_ = true;
  wake_.trigger();
}

void LiveMapNode::work() {
  while (!stop_.load()) {
    waitset_.wait(kMaxWaitSlice);
    wake_.reset();
    take();
    if (write_requested_.exchange(false)) write("on request");
  }
}

void LiveMapNode::take() {
  // Loop-time calls: a failed take (negative code) is retried at the next
  // wake-up; a full batch means more may be waiting.
  int taken = 0;
  do {
    taken = reader_.take([&](const swarm_msgs_MapUpdate& msg, const dds_sample_info_t&) {
      const FuseResult r = map_.fuse(dds::from_msg(msg));
      if (r.rejected && map_.stats().rejected_total() <= kLoggedRejects) {
        spdlog::warn("groundstation: live map: {} refused ({})", r.reason, to_string(*r.rejected));
      }
    });
  } while (taken == static_cast<int>(dds::Reader<swarm_msgs_MapUpdate>::kMaxBatch));
}

bool LiveMapNode::write(const char* why) {
  const std::string tmp = path_ + ".tmp";
  std::string error;
  bool ok = map_.write_binary(tmp, &error);
  if (ok) {
    std::error_code ec;
    std::filesystem::rename(tmp, path_, ec);
    if (ec) {
      ok = false;
      error = path_ + ": " + ec.message();
    }
  }
  ++writes_;
  if (ok) {
    spdlog::info("groundstation: live explored map written to {} ({}): {}", path_, why,
                 map_.summary());
  } else {
    spdlog::error("groundstation: live explored map not written ({}): {}", why, error);
  }
  return ok;
}

bool LiveMapNode::finish() {
  stop_thread();
  take();  // what came after the thread's last look
  const bool ok = write("mission end");
  const dds::RejectCounter& dds_rejects = reader_.rejects();
  spdlog::info(
      "groundstation: live map summary: {}; {} samples refused by the DDS layer's validation, {} "
      "writes",
      map_.summary(), dds_rejects.total(), writes_);
  for (const dds::RejectKindCount& k : dds_rejects.kinds()) {
    spdlog::info("groundstation: live map: samples refused by validation, {}: {}", k.kind, k.count);
  }
  return ok;
}

}  // namespace swarm::groundstation
