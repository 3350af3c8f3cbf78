#include "dispatcher.hpp"

#include <exception>
#include <filesystem>

namespace swarm::console {

Dispatcher::Dispatcher(Scenario scenario, groundstation::DispatchParams params, uint32_t domain_id,
                       ShutdownSignal& shutdown, StateChannel& channel, std::string run_dir)
    : scenario_(std::move(scenario)),
      params_(params),
      domain_id_(domain_id),
      shutdown_(shutdown),
      channel_(channel),
      run_dir_(std::move(run_dir)) {}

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

std::string Dispatcher::report_path(uint32_t id) const {
  if (run_dir_.empty()) return "";
  const std::filesystem::path dir(run_dir_);
  std::error_code ec;
  if (!std::filesystem::exists(dir / "report.md", ec)) return (dir / "report.md").string();
  return (dir / ("report-mission-" + std::to_string(id) + ".md")).string();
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
    const std::string report = report_path(id);
    const groundstation::MissionOutcome outcome = node.run(report);
    {
      std::lock_guard lock(mutex_);
      node_ = nullptr;
    }
    std::error_code ec;
    const std::string where = report.empty() ? ""
                              : std::filesystem::exists(report, ec)
                                  ? "; report " + report
                                  : "; the report could not be written to " + report;
    channel_.add_note("dispatch: mission " + std::to_string(id) + " " +
                      groundstation::to_string(outcome) + where);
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
