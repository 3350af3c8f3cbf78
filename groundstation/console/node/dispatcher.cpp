#include "dispatcher.hpp"

#include <exception>

namespace swarm::console {

Dispatcher::Dispatcher(Scenario scenario, groundstation::DispatchParams params, uint32_t domain_id,
                       ShutdownSignal& shutdown, StateChannel& channel)
    : scenario_(std::move(scenario)),
      params_(params),
      domain_id_(domain_id),
      shutdown_(shutdown),
      channel_(channel) {}

Dispatcher::~Dispatcher() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    if (node_) node_->request_stop();
  }
  if (thread_.joinable()) thread_.join();
}

std::string Dispatcher::start(groundstation::MissionConfig mission,
                              groundstation::TimedRoute route) {
  std::lock_guard lock(mutex_);
  if (running_.load()) return "a dispatched mission is still being followed";
  if (thread_.joinable()) thread_.join();  // the previous one has ended
  running_ = true;
  thread_ = std::thread(&Dispatcher::run, this, std::move(mission), std::move(route));
  return {};
}

void Dispatcher::run(groundstation::MissionConfig mission, groundstation::TimedRoute route) {
  const uint32_t id = mission.mission_id;
  try {
    // The console's own loop holds the signal's wake-up; this node notices
    // a shutdown within its wait slice.
    groundstation::DispatchNode node(scenario_, std::move(mission), params_, domain_id_, shutdown_,
                                     std::move(route), /*wake_on_signal=*/false);
    {
      std::lock_guard lock(mutex_);
      node_ = &node;
      if (stop_) node.request_stop();
    }
    channel_.add_note("dispatch: mission " + std::to_string(id) +
                      " published; EXECUTE once every agent holds it");
    const groundstation::MissionOutcome outcome = node.run("");
    {
      std::lock_guard lock(mutex_);
      node_ = nullptr;
    }
    channel_.add_note("dispatch: mission " + std::to_string(id) + " " +
                      groundstation::to_string(outcome));
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(mutex_);
      node_ = nullptr;
    }
    channel_.add_note("dispatch: mission " + std::to_string(id) + " failed: " + e.what());
  }
  running_ = false;
}

}  // namespace swarm::console
