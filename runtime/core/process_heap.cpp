#include <cstdint>
#include <cstdlib>

#include <rapteam/core/process_heap.hpp>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace rapteam {

void prepare_heap_for_large_working_set(std::size_t bytes) {
#if defined(__GLIBC__) && defined(__linux__)
  // Blocks up to glibc's largest mmap threshold come from the heap, and the heap is never
  // trimmed: a buffer freed and allocated again by the next layer reuses pages already faulted
  // in, where an mmap'ed block would be unmapped and faulted in anew.
  constexpr int kMaxMmapThreshold = 32 << 20;  // glibc's DEFAULT_MMAP_THRESHOLD_MAX on 64 bits
  mallopt(M_MMAP_THRESHOLD, kMaxMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  if (bytes == 0 || bytes > static_cast<std::size_t>(kMaxMmapThreshold) - 4096) {
    return;
  }
  // Grow the heap by `bytes` at once, ask for huge pages over that span (the kernel honours it
  // for the 2 MiB-aligned parts when transparent huge pages are in "madvise" or "always" mode),
  // and give the block back to the allocator, which hands it out again from the bottom up.
  void* block = std::malloc(bytes);
  if (block == nullptr) {
    return;
  }
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = (reinterpret_cast<std::uintptr_t>(block) + kPage - 1) & ~(kPage - 1);
  const auto end =
      (reinterpret_cast<std::uintptr_t>(block) + malloc_usable_size(block)) & ~(kPage - 1);
  if (end > begin) {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice only
  }
  std::free(block);
#else
  (void)bytes;
#endif
}

}  // namespace rapteam
