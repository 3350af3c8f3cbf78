// Clean shutdown on SIGINT/SIGTERM without a global flag or an async-signal
// handler: the signals are blocked in every thread and one watcher thread
// receives them with sigwait, sets the flag and calls the wake-up callback
// (e.g. triggering a DDS guard condition so a blocked waitset returns).
//
// Construct it first thing in main(), before any other thread exists, so that
// every later thread inherits the blocked signal mask.
#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace swarm {

class ShutdownSignal {
 public:
  ShutdownSignal();
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  // Called from the watcher thread when a signal arrives. Set it once, early.
  void on_signal(std::function<void()> wake);
  bool requested() const { return requested_.load(); }
  int signal_number() const { return signal_.load(); }
  // Lets the program itself ask for shutdown (mission ended).
  void request();

 private:
  std::atomic<bool> requested_{false};
  std::atomic<int> signal_{0};
  std::function<void()> wake_;
  std::atomic<bool> wake_set_{false};
  std::thread watcher_;
};

}  // namespace swarm
