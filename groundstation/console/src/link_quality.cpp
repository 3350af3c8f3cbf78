#include "swarm/console/link_quality.hpp"

#include <string>

#include "swarm/common/config.hpp"

namespace swarm::console {

LinkQuality::LinkQuality(double window_s) : window_s_(window_s) {
  if (!(window_s > 0.0)) {
    throw ConfigError("link_window_s must be > 0, got " + std::to_string(window_s));
  }
}

void LinkQuality::on_heartbeat(uint32_t seq, double now_s) {
  while (!recent_.empty() && recent_.front().time_s <= now_s - window_s_) recent_.pop_front();
  if (newest_seq_ && seq == *newest_seq_) return;
  uint64_t missed = 0;
  if (newest_seq_ && seq > *newest_seq_) {
    missed = seq - *newest_seq_ - 1;
  } else if (newest_seq_) {
    ++restarts_;  // counted afresh from here; nothing known of the seqs before
  }
  newest_seq_ = seq;
  ++received_total_;
  missed_total_ += missed;
  recent_.push_back({now_s, missed});
}

LinkSummary LinkQuality::summary(double now_s) const {
  LinkSummary s;
  s.received_total = received_total_;
  s.missed_total = missed_total_;
  s.restarts = restarts_;
  for (const Received& r : recent_) {
    if (r.time_s <= now_s - window_s_) continue;
    ++s.received_in_window;
    s.missed_in_window += r.missed_before;
  }
  if (s.received_in_window > 0) {
    s.loss = static_cast<double>(s.missed_in_window) /
             static_cast<double>(s.missed_in_window + s.received_in_window);
  }
  return s;
}

}  // namespace swarm::console
