// How well one UAV's heartbeats reach the console: the fraction lost over a
// sliding window of console time, from the gaps in their sequence numbers
// (an agent counts its heartbeats 1, 2, 3, ...). swarm/heartbeat is
// reliable with keep-last 1, so a heartbeat the console never sees was
// superseded by a newer one before it got through: a congested or lossy
// link, or a stalled reader. That is the part of the link the operator's
// view depends on. An agent that restarts counts from 1 again: a seq below
// the newest starts the count afresh (a restart, not a loss).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

namespace swarm::console {

struct LinkSummary {
  // Missed / (missed + received) over the window; nullopt without a
  // heartbeat in it.
  std::optional<double> loss;
  uint32_t received_in_window = 0;
  uint64_t missed_in_window = 0;
  uint64_t received_total = 0;
  uint64_t missed_total = 0;  // seqs skipped since the console started
  uint32_t restarts = 0;      // seq went back (the agent restarted)
};

class LinkQuality {
 public:
  // `window_s` > 0: console seconds of history the loss is computed over.
  explicit LinkQuality(double window_s);

  // A heartbeat with `seq` received at console time `now_s` (non-decreasing
  // over calls). A repeated seq changes nothing.
  void on_heartbeat(uint32_t seq, double now_s);
  // The loss over (now_s - window_s, now_s].
  LinkSummary summary(double now_s) const;

 private:
  struct Received {
    double time_s;
    uint64_t missed_before;  // seqs skipped between the previous heartbeat and this one
  };
  double window_s_;
  std::deque<Received> recent_;  // within window_s of the newest call
  std::optional<uint32_t> newest_seq_;
  uint64_t received_total_ = 0;
  uint64_t missed_total_ = 0;
  uint32_t restarts_ = 0;
};

}  // namespace swarm::console
