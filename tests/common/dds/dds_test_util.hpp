// Helpers for tests that talk over DDS on loopback. Every test uses its own
// domain id so that ctest can run them in parallel.
#pragma once

#include <chrono>
#include <thread>

#include "swarm/dds/entities.hpp"

namespace swarm::dds::testing {

// Upper bound on discovery/delivery on loopback; generous for a loaded CI.
inline constexpr std::chrono::seconds kDeliveryTimeout{10};

template <class T>
bool wait_matched(const Writer<T>& w, int count = 1) {
  const auto until = std::chrono::steady_clock::now() + kDeliveryTimeout;
  while (std::chrono::steady_clock::now() < until) {
    if (w.matched_readers() >= count) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Takes until `want` samples were delivered or the timeout passed; calls f
// for each. Returns the number delivered.
template <class T, class F>
int take_until(const Participant& p, Reader<T>& r, int want, F&& f,
               std::chrono::nanoseconds timeout = kDeliveryTimeout) {
  WaitSet ws(p);
  ws.attach(r);
  int got = 0;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (got < want && std::chrono::steady_clock::now() < until) {
    ws.wait(std::chrono::milliseconds(50));
    const int n = r.take(f);
    if (n > 0) got += n;
  }
  return got;
}

}  // namespace swarm::dds::testing
