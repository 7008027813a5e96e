// PrefetchLine: asks the memory for the cache line holding p, without waiting for it and
// without changing anything.
//
// Why not __builtin_prefetch alone: GCC 12 with link-time optimisation (our Release build)
// drops it, and _mm_prefetch with it, from the final code, leaving no prefetch instruction in
// the program; an asm statement survives. Clang keeps the builtin, and other targets get it.
#pragma once

#include <cstddef>

namespace medea {

[[gnu::always_inline]] inline void PrefetchLine(const void* p) {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(p)));
#else
  __builtin_prefetch(p);
#endif
}

// The same for a line read once and then not again for a long while (a robot's weights, once
// a step): the non-temporal hint asks that the line, once evicted from the core's own caches,
// does not take a place in the shared cache. In a large swarm the weights alone are larger than
// the shared cache, and kept there they would push out what is read again within the step (the
// neighbour snapshot, the broadcast filter, the proximity readings).
[[gnu::always_inline]] inline void PrefetchLineUsedOnce(const void* p) {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  asm volatile("prefetchnta %0" : : "m"(*static_cast<const char*>(p)));
#else
  __builtin_prefetch(p, 0, 0);
#endif
}

inline constexpr std::size_t kCacheLineBytes = 64;

// Asks for every line of the bytes [p, p + size), with PrefetchLine or, for bytes read once,
// PrefetchLineUsedOnce. (The last byte is asked for on its own: [p, p + size) can end in a line
// that no step of kCacheLineBytes from p reaches.)
inline void PrefetchBytes(const void* p, std::size_t size) {
  const char* first = static_cast<const char*>(p);
  for (std::size_t offset = 0; offset < size; offset += kCacheLineBytes) {
    PrefetchLine(first + offset);
  }
  if (size > 0) PrefetchLine(first + size - 1);
}

inline void PrefetchBytesUsedOnce(const void* p, std::size_t size) {
  const char* first = static_cast<const char*>(p);
  for (std::size_t offset = 0; offset < size; offset += kCacheLineBytes) {
    PrefetchLineUsedOnce(first + offset);
  }
  if (size > 0) PrefetchLineUsedOnce(first + size - 1);
}

}  // namespace medea
