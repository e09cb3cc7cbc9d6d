#include "AllocationCounter.h"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

// AddressSanitizer owns operator new/delete and reports a replaced pair as an alloc-dealloc mismatch.
#if defined(__SANITIZE_ADDRESS__)
#define KNEESIM_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KNEESIM_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef KNEESIM_COUNT_ALLOCATIONS
#define KNEESIM_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

namespace kneesim::test {

bool allocationCountingWorks() { return KNEESIM_COUNT_ALLOCATIONS != 0; }

AllocationScope::AllocationScope() {
  g_allocations.store(0);
  g_counting.store(true);
}
AllocationScope::~AllocationScope() { g_counting.store(false); }
long AllocationScope::count() const { return g_allocations.load(); }

}  // namespace kneesim::test

#if KNEESIM_COUNT_ALLOCATIONS
namespace {
// nullptr when out of memory; the throwing forms turn that into std::bad_alloc.
void* countedAlloc(std::size_t n, std::size_t align) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (align > alignof(std::max_align_t)) return std::aligned_alloc(align, (n + align - 1) / align * align);
  return std::malloc(n ? n : 1);
}
void* countedOrThrow(std::size_t n, std::size_t align) {
  if (void* p = countedAlloc(n, align)) return p;
  throw std::bad_alloc();
}
std::size_t alignOf(std::align_val_t a) { return static_cast<std::size_t>(a); }
}  // namespace

void* operator new(std::size_t n) { return countedOrThrow(n, 0); }
void* operator new[](std::size_t n) { return countedOrThrow(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return countedOrThrow(n, alignOf(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return countedOrThrow(n, alignOf(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return countedAlloc(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return countedAlloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return countedAlloc(n, alignOf(a)); }
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return countedAlloc(n, alignOf(a)); }
// malloc and aligned_alloc memory are both released by free.
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
#endif
