#include "tests/support/allocation_counter.h"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

std::atomic<long> g_allocation_count{0};

void* counted_malloc(std::size_t n) noexcept {
  g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}

void* counted_allocation(std::size_t n) {
  if (void* p = counted_malloc(n)) return p;
  throw std::bad_alloc();
}

}  // namespace

long crashfit::test::allocations() { return g_allocation_count.load(std::memory_order_relaxed); }

// Every replaceable form that frees with the replaced delete is replaced, the nothrow forms too
// (std::stable_sort's temporary buffer uses them), so that new and delete always pair under
// AddressSanitizer. The aligned forms are left to the library: they pair with its aligned delete.
// Not inlined, so that GCC does not pair the malloc inside with a delete-expression's free
// (-Wmismatched-new-delete), although the replacement pair is consistent.
[[gnu::noinline]] void* operator new(std::size_t n) { return counted_allocation(n); }
[[gnu::noinline]] void* operator new[](std::size_t n) { return counted_allocation(n); }
[[gnu::noinline]] void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_malloc(n); }
[[gnu::noinline]] void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_malloc(n); }
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
