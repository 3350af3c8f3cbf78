// A child process that cannot outlive its owner: started with fork/exec,
// killed by the kernel if the parent dies (PR_SET_PDEATHSIG), and terminated
// and reaped by the destructor if it still runs. The benchmark starts N agent
// stand-ins and ddsperf this way; none may be left behind, also on an error
// or Ctrl-C.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace swarm::bench {

class ChildProcess {
 public:
  // Starts argv[0] (a path, or a name looked up in PATH) with argv. With
  // `capture_stdout` its standard output goes to a pipe read by
  // read_stdout(); otherwise it inherits ours. Throws std::runtime_error if
  // the process cannot be started.
  ChildProcess(const std::vector<std::string>& argv, bool capture_stdout);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) = delete;

  pid_t pid() const { return pid_; }
  // The exit status (0..255, or 128 + signal) once it has ended; nullopt
  // while it runs. Reaps it.
  std::optional<int> poll();
  // Waits at most `timeout` for it to end.
  std::optional<int> wait_for(std::chrono::milliseconds timeout);
  // SIGTERM, then SIGKILL after `grace`; always reaps. Returns the status.
  int terminate(std::chrono::milliseconds grace);
  // Reads the captured standard output until the process closes it or
  // `timeout` passes; returns what was read.
  std::string read_stdout(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::optional<int> status_;
};

// True if `name` is an executable file in one of PATH's directories.
bool in_path(const std::string& name);

// CPU time (all live threads) a running process has used so far, in
// seconds: from /proc/<pid>/task/*/schedstat (ns), else /proc/<pid>/stat
// (user + system, one clock tick, 10 ms); nullopt if neither can be read.
std::optional<double> process_cpu_s(pid_t pid);

// CPU time of this process (all threads), from getrusage, in seconds.
std::optional<double> self_cpu_s();

}  // namespace swarm::bench
