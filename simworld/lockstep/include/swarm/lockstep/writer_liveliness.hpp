// Which agents' heartbeat writers count as alive for the lockstep failure
// rule (lockstep.hpp), from the heartbeat reader's DDS liveliness reports and
// the heartbeats themselves. No DDS types: writers are publication handles.
//
// A report names one writer, but Cyclone can merge the changes of several
// writers into one report (dds/status_listener.hpp): two agents killed
// together lose their leases in the same instant, and the second loss is
// then only named when the participant lease ends, 10 s later. The reader's
// own count of alive writers (alive_total) does see both. So when more
// writers are named alive than DDS counts, the losses not named are given to
// the named-alive writers that are silent: no heartbeat for silence_s (the
// liveliness lease; a running agent heartbeats several times within it).
// A healthy writer keeps heartbeating and stays alive; nothing changes while
// the counts agree.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>

namespace swarm::simworld {

class WriterLiveliness {
 public:
  // What a heartbeat told about its writer.
  enum class Seen {
    kKnown,        // a writer seen before
    kFirstWriter,  // the first writer of this UAV
    kNewWriter     // a further writer for a UAV that had one (a restarted process)
  };

  // silence_s (wall): a named-alive writer without a heartbeat this long is
  // taken for one of the losses DDS counted but did not name.
  explicit WriterLiveliness(double silence_s);

  // A heartbeat of `uav` taken at wall time `wall` from `writer`. A writer's
  // first heartbeat makes it alive (it is running).
  Seen on_heartbeat(uint64_t writer, uint16_t uav, double wall);
  // A liveliness report: the writer named (ignored if it never sent a
  // heartbeat), which way it went (nullopt: unknown, a merged report) and
  // the reader's count of alive writers after the change.
  void on_report(uint64_t writer, std::optional<bool> alive, uint32_t alive_total);

  // Whether any writer of `uav` counts as alive at wall time `wall`.
  bool alive(uint16_t uav, double wall) const;
  // Writers named alive beyond DDS's count: losses not named (0: the counts agree).
  uint32_t unnamed_losses() const;
  // Every UAV that sent a heartbeat, ascending.
  std::set<uint16_t> uavs() const;

 private:
  struct Writer {
    uint16_t uav = 0;
    bool named_alive = true;
    double last_heartbeat_wall = 0.0;
  };
  double silence_s_;
  std::map<uint64_t, Writer> writers_;
  std::optional<uint32_t> alive_total_;  // none before the first report
};

}  // namespace swarm::simworld
