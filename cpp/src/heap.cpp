#include "golem/heap.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#define GOLEM_GLIBC_HEAP 1
#endif

#include "sanitized_build.hpp"
#if defined(GOLEM_ASAN) || defined(GOLEM_TSAN)
#define GOLEM_SANITIZED_HEAP 1  // a sanitizer's allocator, not glibc's
#endif

namespace golem {

#if defined(GOLEM_GLIBC_HEAP) && !defined(GOLEM_SANITIZED_HEAP)
namespace {

/// Whether the kernel gives huge pages where asked (the setting is
/// "always" or "madvise", not "never").
bool huge_pages_on_request() {
    std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
    const std::string text((std::istreambuf_iterator<char>(setting)), std::istreambuf_iterator<char>());
    return !text.empty() && text.find("[never]") == std::string::npos;
}

}  // namespace
#endif

bool prefer_huge_pages(std::size_t reserve_mib) {
#if defined(GOLEM_GLIBC_HEAP) && !defined(GOLEM_SANITIZED_HEAP)
    const char* wanted = std::getenv("GOLEM_HUGE_PAGES");
    if (wanted != nullptr && std::strcmp(wanted, "0") == 0) return false;
    if (!huge_pages_on_request()) return false;
    constexpr std::size_t kMiB = std::size_t{1} << 20;
    constexpr std::size_t kHuge = 2 * kMiB;
    constexpr std::size_t kStep = 16 * kMiB;          // heap steps, under the largest mmap threshold
    constexpr std::size_t kLargestServed = 32 * kMiB;  // glibc's largest M_MMAP_THRESHOLD
    const std::size_t reserve = std::min<std::size_t>(std::max<std::size_t>(reserve_mib, 16), 1024) * kMiB;

    // One arena (a thread's own arena is an mmap'd heap this cannot
    // advise), allocations up to 32 MiB from it, and the reserve kept.
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_MMAP_THRESHOLD, static_cast<int>(kLargestServed));
    mallopt(M_TRIM_THRESHOLD, static_cast<int>(reserve + kLargestServed));

    // Grow the heap by the reserve, and give it back to malloc at once:
    // it stays the heap's (the trim threshold), untouched.
    const auto heap_end = [] { return reinterpret_cast<std::uintptr_t>(sbrk(0)); };
    const std::uintptr_t start = heap_end();
    void* steps[1024 / 16 + 1] = {};
    std::size_t made = 0;
    while (made < std::size(steps) && heap_end() - start < reserve) {
        const std::uintptr_t before = heap_end();
        steps[made] = std::malloc(kStep);
        if (steps[made] == nullptr) break;
        ++made;
        if (heap_end() == before) break;  // not served by growing the heap
    }
    for (std::size_t i = 0; i < made; ++i) std::free(steps[i]);

    const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const std::uintptr_t from = (start + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t to = heap_end() & ~(page - 1);
    if (to <= from) return false;
    return madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE) == 0;
#else
    (void)reserve_mib;
    return false;
#endif
}

}  // namespace golem
