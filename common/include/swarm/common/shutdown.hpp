// Clean shutdown on SIGINT/SIGTERM without a global flag or an async-signal
// handler: the signals are blocked in every thread and one watcher thread
// receives them with sigwait, sets the flag and calls the wake-up callback
// (e.g. triggering a DDS guard condition so a blocked waitset returns).
//
// Construct it first thing in main(), before any other thread exists, so that
// every later thread inherits the blocked signal mask.
//
// With kUserRequests the watcher also takes SIGUSR1, a request to the running
// program that is not a shutdown (the ground station writes its live map):
// it calls the callback of on_user_request, or ignores the signal while
// none is set. Without it SIGUSR1 keeps its default action.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

namespace swarm {

class ShutdownSignal {
 public:
  enum UserRequests { kNoUserRequests, kUserRequests };
  explicit ShutdownSignal(UserRequests user_requests = kNoUserRequests);
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  // Called from the watcher thread when a signal arrives. Set it once, early.
  void on_signal(std::function<void()> wake);
  // Called from the watcher thread on SIGUSR1 (kUserRequests only). May be
  // set, replaced and cleared (empty function) at any time: once it
  // returns, the previous callback is not running and is never called again.
  void on_user_request(std::function<void()> callback);
  bool requested() const { return requested_.load(); }
  int signal_number() const { return signal_.load(); }
  // Lets the program itself ask for shutdown (mission ended).
  void request();

 private:
  std::atomic<bool> requested_{false};
  std::atomic<int> signal_{0};
  std::function<void()> wake_;
  std::atomic<bool> wake_set_{false};
  std::mutex user_request_mutex_;
  std::function<void()> user_request_;  // guarded by user_request_mutex_
  std::thread watcher_;
};

}  // namespace swarm
