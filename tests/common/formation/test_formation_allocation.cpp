// The local planner calls the formation metric thousands of times per replan:
// a call must not touch the heap. Eigen allocates with malloc (not operator
// new), so this executable interposes glibc's malloc with a counting wrapper
// around __libc_malloc (the only way to observe heap use from a test); it is
// kept apart from the other tests for that reason.
//
// Under ASan or TSan the sanitizer owns malloc: a second definition would
// run before the sanitizer has set up its shadow memory (the program crashed
// in its own start-up) and would hand glibc blocks to the sanitizer's free.
// There the test counts through the sanitizer's allocation hook instead,
// which sees every malloc and operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "swarm/formation/laplacian_similarity.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SWARM_SANITIZER_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SWARM_SANITIZER_ALLOCATOR 1
#endif
#endif

namespace {
std::atomic<long> g_allocations{0};  // test instrumentation only
}  // namespace

#ifdef SWARM_SANITIZER_ALLOCATOR
// From the sanitizers' allocator_interface.h (not shipped with gcc 12).
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void* ptr, std::size_t size),
    void (*free_hook)(const volatile void* ptr));
namespace {
void count_allocation(const volatile void*, std::size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
void ignore_free(const volatile void*) {}
// Installs the counting hook; false if the sanitizer refused it.
bool start_counting() {
  return __sanitizer_install_malloc_and_free_hooks(&count_allocation, &ignore_free) != 0;
}
}  // namespace
#else
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
namespace {
bool start_counting() { return true; }  // the wrapper above counts from the start
}  // namespace
#endif

namespace swarm::formation {
namespace {

TEST(LaplacianSimilarityAllocation, EvaluationDoesNotAllocate) {
  ASSERT_TRUE(start_counting());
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
