#pragma once
// A counting replacement of the global operator new, for tests that pin "no heap allocation".
// Include it in exactly one source file of a test executable of its own: the replacement then
// affects nothing else.
#include <atomic>
#include <cstdlib>
#include <new>

namespace magsim::testing {
inline std::atomic<long> g_allocations{0};
inline long Allocations() { return g_allocations.load(); }
}  // namespace magsim::testing

void* operator new(std::size_t size) {
  ++magsim::testing::g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
