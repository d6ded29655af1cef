// The process's heap in transparent huge pages: golem's searches make
// millions of small allocations, and on virtual machines each first touch
// of a 4 KiB page costs microseconds (docs/performance.md, "Page faults").
#pragma once

#include <cstddef>

namespace golem {

/// Asks the C library (glibc on Linux) to serve the process's allocations
/// from one heap, the first `reserve_mib` MiB of which the kernel may back
/// with transparent huge pages (madvise(MADV_HUGEPAGE)).  The golem CLI
/// calls it first thing; a program embedding golem may too.
///
/// Call it at the start of main(), before other threads start and before
/// much is allocated.  It makes every thread share one malloc arena,
/// serves allocations under 32 MiB from the heap, and keeps up to
/// `reserve_mib` MiB of freed heap in the process rather than giving it
/// back to the system.  The reserve is address space: memory is resident
/// only where it is used.
///
/// False, with nothing changed, where it does not apply: not glibc on
/// Linux, a sanitizer's allocator, transparent huge pages off
/// (/sys/kernel/mm/transparent_hugepage/enabled says never), or the
/// environment variable GOLEM_HUGE_PAGES set to 0.  False too when the
/// heap could not grow by the reserve or the kernel refused the advice;
/// the allocator's settings above are changed then all the same.
bool prefer_huge_pages(std::size_t reserve_mib = 256);

}  // namespace golem
