// Proves that the core allocates nothing: the global allocation functions (operator new and
// delete in all their forms, and malloc/calloc/realloc/free through glibc's __libc_*) are
// replaced by counting versions, and 100,000 ticks of Core with both arms engaged and
// moving must leave the count at zero. Its own executable, so the replacement touches no
// other test. Under AddressSanitizer (which owns malloc) the test is skipped.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "tests/control/control_fixture.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
[[maybe_unused]] void note() {  // unused under ASan, which owns malloc
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
}
}  // namespace

#if !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  note();
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void free(void* p) {
  __libc_free(p);
}
}
void* operator new(std::size_t n) {
  note();
  void* p = __libc_malloc(n == 0 ? 1 : n);
  if (p == nullptr) std::abort();
  return p;
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return operator new(n, std::nothrow);
}
void operator delete(void* p) noexcept {
  __libc_free(p);
}
void operator delete[](void* p) noexcept {
  __libc_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  __libc_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  __libc_free(p);
}
#endif

namespace teleop::control {
namespace {

template <class S, class Profile>
long allocations_in_ticks(long ticks) {
  testing::Loop<S, Profile> loop(0.1);
  loop.run(3);
  loop.click_grip(0);
  loop.click_grip(1);
  loop.left_pad(0.3, 0.8, true);
  g_allocations = 0;
  g_counting = true;
  for (long k = 0; k < ticks; ++k) {
    const double w = 0.01 * static_cast<double>(k);
    for (std::size_t i = 0; i < 2; ++i) {
      auto& p = loop.in.hands[i].pose.pose.position_m;
      p[1] = math::from_double<S>(1.1 + 0.05 * std::sin(w));
      p[2] = math::from_double<S>(-0.3 + 0.05 * std::cos(w));
    }
    loop.right_pad(0.0, (k / 500) % 2 == 0 ? 0.9 : 0.0, (k / 250) % 2 == 0);
    loop.tick();
  }
  g_counting = false;
  return g_allocations.load();
}

TEST(NoHeap, HundredThousandTicksOfCoreAllocateNothing) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer owns the allocator";
#else
  // The counter itself works (sanity check against a silent replacement failure).
  g_allocations = 0;
  g_counting = true;
  void* volatile probe = std::malloc(16);
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.load(), 1);
  EXPECT_EQ((allocations_in_ticks<double, profiles::TiagoProfile>(100000)), 0);
  EXPECT_EQ((allocations_in_ticks<float, profiles::TiagoProfile>(100000)), 0);
#endif
  RecordProperty("sizeof_Core_tiago_double",
                 static_cast<int>(sizeof(Core<double, profiles::TiagoProfile>)));
  RecordProperty("sizeof_Core_tiago_float",
                 static_cast<int>(sizeof(Core<float, profiles::TiagoProfile>)));
  std::printf("sizeof(Core<double, TiagoProfile>) = %zu bytes\n",
              sizeof(Core<double, profiles::TiagoProfile>));
  std::printf("sizeof(Core<float, TiagoProfile>) = %zu bytes\n",
              sizeof(Core<float, profiles::TiagoProfile>));
}

}  // namespace
}  // namespace teleop::control
