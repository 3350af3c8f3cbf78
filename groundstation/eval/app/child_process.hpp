// A child process of swarm-eval (swarm-worldgen, deploy/launch_local.sh),
// started with posix_spawn in its own process group so that a timeout can
// stop the launcher and everything it started, and nothing else.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace swarm::eval {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with stdout and stderr appended to `log_file`
  // and stdin from /dev/null. `extra_env` entries (NAME=value) are added to
  // the environment. Check started() / error().
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_file,
               const std::vector<std::string>& extra_env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  const std::string& error() const { return error_; }
  // Non-blocking: the exit code once the process has ended (128 + signal
  // when it was killed by a signal), else nullopt.
  std::optional<int> poll();
  // SIGTERM to the process group, then SIGKILL after `grace_s` seconds;
  // returns the exit status as poll() does.
  int stop(double grace_s);

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string error_;
};

}  // namespace swarm::eval
