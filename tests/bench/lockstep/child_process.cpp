#include "child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

namespace swarm::bench {
namespace {

// How often wait_for and terminate look at the child again.
constexpr std::chrono::milliseconds kPollStep{5};
// Exit status of a child whose exec failed (the shell's convention).
constexpr int kExecFailedStatus = 127;

int decode_status(int raw) {
  if (WIFEXITED(raw)) return WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) return 128 + WTERMSIG(raw);
  return 255;
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, bool capture_stdout) {
  if (argv.empty()) throw std::runtime_error("ChildProcess: empty argv");
  // Everything the child touches between fork and exec is prepared here:
  // after fork in a multi-threaded parent (Cyclone's threads) only
  // async-signal-safe calls are allowed.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int out_pipe[2] = {-1, -1};
  if (capture_stdout && pipe2(out_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  // Reports a failed exec: the write end closes on a successful exec.
  int err_pipe[2] = {-1, -1};
  if (pipe2(err_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t parent = getpid();
  sigset_t none;
  sigemptyset(&none);

  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    // The kernel kills the child when the parent thread dies, so that a
    // SIGKILLed benchmark leaves no agent behind; the getppid check closes
    // the race with a parent that died before prctl.
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(kExecFailedStatus);
    // The parent blocks SIGINT/SIGTERM in all threads (ShutdownSignal) and
    // exec keeps the mask: unblock them, or SIGTERM would not stop ddsperf.
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (capture_stdout) dup2(out_pipe[1], STDOUT_FILENO);
    execvp(args[0], args.data());
    const int e = errno;
    if (write(err_pipe[1], &e, sizeof(e)) < 0) {
      // Nothing left to report it with.
    }
    _exit(kExecFailedStatus);
  }
  close(err_pipe[1]);
  if (capture_stdout) {
    close(out_pipe[1]);
    stdout_fd_ = out_pipe[0];
  }
  int exec_errno = 0;
  ssize_t n = 0;
  do {
    n = read(err_pipe[0], &exec_errno, sizeof(exec_errno));
  } while (n < 0 && errno == EINTR);
  close(err_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof(exec_errno))) {
    wait_for(std::chrono::milliseconds(1000));
    if (stdout_fd_ >= 0) close(stdout_fd_);
    stdout_fd_ = -1;
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(exec_errno));
  }
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      stdout_fd_(std::exchange(other.stdout_fd_, -1)),
      status_(other.status_) {}

ChildProcess::~ChildProcess() {
  constexpr std::chrono::milliseconds kDestructorGrace{2000};
  if (pid_ > 0 && !status_) terminate(kDestructorGrace);
  if (stdout_fd_ >= 0) close(stdout_fd_);
}

std::optional<int> ChildProcess::poll() {
  if (status_ || pid_ <= 0) return status_;
  int raw = 0;
  const pid_t r = waitpid(pid_, &raw, WNOHANG);
  if (r == pid_) status_ = decode_status(raw);
  if (r < 0 && errno == ECHILD) status_ = 255;  // reaped elsewhere: gone
  return status_;
}

std::optional<int> ChildProcess::wait_for(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!poll() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(kPollStep);
  return status_;
}

int ChildProcess::terminate(std::chrono::milliseconds grace) {
  if (poll()) return *status_;
  kill(pid_, SIGTERM);
  if (wait_for(grace)) return *status_;
  kill(pid_, SIGKILL);
  int raw = 0;
  pid_t r = 0;
  do {
    r = waitpid(pid_, &raw, 0);  // SIGKILL cannot be ignored: this returns
  } while (r < 0 && errno == EINTR);
  status_ = r == pid_ ? decode_status(raw) : 255;
  return *status_;
}

std::string ChildProcess::read_stdout(std::chrono::milliseconds timeout) {
  std::string out;
  if (stdout_fd_ < 0) return out;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  char buf[4096];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{stdout_fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    const ssize_t n = read(stdout_fd_, buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: the child closed its output
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

bool in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string file = dir + "/" + name;
    struct stat st {};
    if (stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(file.c_str(), X_OK) == 0)
      return true;
  }
  return false;
}

namespace {

// Sum over the process's threads of the time on a CPU, in ns, from
// /proc/<pid>/task/<tid>/schedstat (first field); nullopt without schedstat.
std::optional<double> schedstat_cpu_s(pid_t pid) {
  std::error_code ec;
  std::filesystem::directory_iterator tasks("/proc/" + std::to_string(pid) + "/task", ec);
  if (ec) return std::nullopt;
  unsigned long long sum_ns = 0;
  bool any = false;
  for (const auto& task : tasks) {
    std::ifstream f(task.path() / "schedstat");
    unsigned long long on_cpu_ns = 0;
    if (f >> on_cpu_ns) {
      sum_ns += on_cpu_ns;
      any = true;
    }
  }
  if (!any) return std::nullopt;
  return static_cast<double>(sum_ns) * 1e-9;
}

std::optional<double> stat_cpu_s(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(f, line)) return std::nullopt;
  // The command name (field 2) may hold spaces and ')': fields after the
  // last ')' are space separated; utime and stime are fields 14 and 15.
  const std::size_t close = line.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  constexpr int kFieldsBeforeUtime = 11;  // state (3) .. cmajflt (13)
  for (int i = 0; i < kFieldsBeforeUtime; ++i) rest >> field;
  unsigned long long utime = 0, stime = 0;
  if (!(rest >> utime >> stime)) return std::nullopt;
  const long ticks_per_s = sysconf(_SC_CLK_TCK);
  if (ticks_per_s <= 0) return std::nullopt;
  return static_cast<double>(utime + stime) / static_cast<double>(ticks_per_s);
}

}  // namespace

std::optional<double> process_cpu_s(pid_t pid) {
  // schedstat counts in ns; stat only in clock ticks (10 ms), too coarse
  // for a few hundred microseconds per tick over a short run.
  if (auto s = schedstat_cpu_s(pid)) return s;
  return stat_cpu_s(pid);
}

std::optional<double> self_cpu_s() {
  rusage ru{};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return std::nullopt;
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return s(ru.ru_utime) + s(ru.ru_stime);
}

}  // namespace swarm::bench
