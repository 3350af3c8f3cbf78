// ShutdownSignal: SIGUSR1 is a user request (not a shutdown) when the
// program asks for it, ignored while no callback is set.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>

#include "swarm/common/shutdown.hpp"

namespace swarm {
namespace {

TEST(ShutdownSignal, Sigusr1CallsTheUserRequestAndIsNoShutdown) {
  ShutdownSignal signal(ShutdownSignal::kUserRequests);
  std::mutex mutex;
  std::condition_variable called;
  int requests = 0;
  signal.on_user_request([&] {
    std::lock_guard lock(mutex);
    ++requests;
    called.notify_all();
  });
  ASSERT_EQ(kill(getpid(), SIGUSR1), 0);
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(called.wait_for(lock, std::chrono::seconds(10), [&] { return requests == 1; }));
  }
  EXPECT_FALSE(signal.requested());
  // Cleared: the signal is ignored, the process goes on.
  signal.on_user_request({});
  ASSERT_EQ(kill(getpid(), SIGUSR1), 0);
  signal.request();
  EXPECT_TRUE(signal.requested());
  std::lock_guard lock(mutex);
  EXPECT_EQ(requests, 1);
}

}  // namespace
}  // namespace swarm
