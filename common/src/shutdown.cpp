#include "swarm/common/shutdown.hpp"

#include <pthread.h>
#include <signal.h>

#include <stdexcept>
#include <utility>

namespace swarm {
namespace {

sigset_t shutdown_signals(ShutdownSignal::UserRequests user_requests) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  // SIGUSR2 is sent by the destructor to release the watcher.
  sigaddset(&set, SIGUSR2);
  if (user_requests == ShutdownSignal::kUserRequests) sigaddset(&set, SIGUSR1);
  return set;
}

}  // namespace

ShutdownSignal::ShutdownSignal(UserRequests user_requests) {
  sigset_t set = shutdown_signals(user_requests);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) {
    throw std::runtime_error("cannot block SIGINT/SIGTERM for the shutdown watcher");
  }
  watcher_ = std::thread([this, set] {
    int sig = 0;
    while (sigwait(&set, &sig) == 0) {
      if (sig == SIGUSR2) return;
      if (sig == SIGUSR1) {
        std::lock_guard lock(user_request_mutex_);
        if (user_request_) user_request_();
        continue;
      }
      signal_ = sig;
      requested_ = true;
      if (wake_set_.load()) wake_();
    }
  });
}

ShutdownSignal::~ShutdownSignal() {
  pthread_kill(watcher_.native_handle(), SIGUSR2);
  watcher_.join();
}

void ShutdownSignal::on_signal(std::function<void()> wake) {
  wake_ = std::move(wake);
  wake_set_ = true;
}

void ShutdownSignal::on_user_request(std::function<void()> callback) {
  std::lock_guard lock(user_request_mutex_);
  user_request_ = std::move(callback);
}

void ShutdownSignal::request() {
  requested_ = true;
  if (wake_set_.load()) wake_();
}

}  // namespace swarm
