// The heap of a one-shot command that times a search or analysis over a large working set
// (`rapteam frame`, `rapteam sdv`): freshly touched memory costs a page fault per 4 KiB page, and
// on a virtual machine a fault costs microseconds, which made up a quarter of such a command's
// CPU (docs/frame-selection.md, "Issue 16, fourth round").
#pragma once

#include <cstddef>

namespace rapteam {

/// Keeps freed memory in the process and backs the first `bytes` of the heap with transparent
/// huge pages where the system offers them (madvise; one fault per 2 MiB instead of 512), so the
/// buffers that a search allocates, frees and allocates again are faulted in once and cheaply.
/// Changes no result, only where memory comes from; a no-op where the C library or the system
/// lacks the means. Call once, early, from a program's command (it tunes the process's
/// allocator, so a library never calls it).
void prepare_heap_for_large_working_set(std::size_t bytes);

}  // namespace rapteam
