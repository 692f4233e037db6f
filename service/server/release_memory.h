#pragma once
// Gives freed heap memory back to the system. glibc keeps what a thread frees in that thread's
// malloc arena for reuse, and a server's validation runs on many threads (gRPC's, TBB's): after
// a refused request of a few megabytes each arena kept its share, and the server's resident
// memory grew with every refusal (bench/README, "Server memory after hostile requests").
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace spectra::service {

inline void release_freed_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);  // every arena, not only the main one (glibc >= 2.8)
#endif
}

// Caps glibc's malloc arenas at one per core, unless MALLOC_ARENA_MAX says otherwise. By default
// glibc gives up to eight per core, one for each new thread that finds the others busy, and a
// server has dozens of gRPC threads: each arena keeps pages that malloc_trim cannot return when
// a few live blocks pin them, so the heap grew with every refused request even after a trim
// (bench/service_fault_repeats.sh; figures in bench/README). Rendering does not allocate per
// sample, so fewer arenas cost it nothing.
inline void bound_malloc_arenas() {
#if defined(__GLIBC__)
  if (std::getenv("MALLOC_ARENA_MAX") == nullptr)
    mallopt(M_ARENA_MAX, int(std::max(1u, std::thread::hardware_concurrency())));
#endif
}

}  // namespace spectra::service
