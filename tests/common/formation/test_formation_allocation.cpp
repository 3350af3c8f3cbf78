// The local planner calls the formation metric thousands of times per replan:
// a call must not touch the heap. Eigen allocates with malloc (not operator
// new), so this executable interposes glibc's malloc with a counting wrapper
// around __libc_malloc (the only way to observe heap use from a test); it is
// kept apart from the other tests for that reason.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "swarm/formation/laplacian_similarity.hpp"

namespace {
std::atomic<long> g_allocations{0};  // test instrumentation only
}  // namespace

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace swarm::formation {
namespace {

TEST(LaplacianSimilarityAllocation, EvaluationDoesNotAllocate) {
  Eigen::Matrix3Xd desired(3, 5);
  desired << 0, 2, -2, -2, 2, 0, 2, 2, -2, -2, 0, 0, 0, 0, 0;
  LaplacianSimilarity metric(desired);
  Eigen::Matrix3Xd current = desired;
  current(0, 1) += 0.3;
  Eigen::Matrix3Xd gradient(3, 5);
  const long before = g_allocations.load();
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) {
    sum += metric.value(current);
    sum += metric.value_and_gradient(current, gradient);
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(sum, 0.0);
  // The counter itself works (the check above is not vacuous).
  const long probe_before = g_allocations.load();
  Eigen::MatrixXd probe(8, 8);
  probe.setZero();
  EXPECT_GT(g_allocations.load(), probe_before);
}

}  // namespace
}  // namespace swarm::formation
