// Large allocations on transparent huge pages (issue 11, point 3). A mesh of 10^6 quads makes
// arrays of tens to hundreds of MB, and the kernel maps fresh memory one 4 KiB page at a time: on
// this kind of virtual machine those page faults were a quarter of the whole extraction
// (docs/performance.md, "One pass and huge pages"). Where the kernel gives huge pages only on
// request (transparent_hugepage "madvise"), an allocation of 8 MiB or more asks for them (the
// same as glibc's tunable glibc.malloc.hugetlb=1, which a program cannot set for itself). Only a
// hint: where it is refused, or huge pages are off, nothing changes. Linked into the command and
// the benchmarks, not into the libraries (a program using them keeps its own allocation policy).
// Left out under the sanitizers, which replace operator new themselves.
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define AUXMESH_SANITIZED_ALLOCATION
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define AUXMESH_SANITIZED_ALLOCATION
#endif
#endif

#ifndef AUXMESH_SANITIZED_ALLOCATION

namespace {

constexpr std::uintptr_t huge_page = std::uintptr_t(2) << 20;
constexpr std::size_t large = 4 * huge_page;  // smaller ones would leave much of a huge page unused

void* allocate(std::size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (!p) throw std::bad_alloc();
  if (n >= large) {
    const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t first = (start + huge_page - 1) & ~(huge_page - 1), last = (start + n) & ~(huge_page - 1);
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
  return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#endif
