// golem::prefer_huge_pages (cpp/src/heap.cpp): the heap it reserves is
// advised for transparent huge pages, and allocations land in it.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "golem/heap.hpp"
#include "sanitized_build.hpp"

namespace {

bool sanitized() {
#if defined(GOLEM_ASAN) || defined(GOLEM_TSAN)
    return true;
#else
    return false;
#endif
}

bool huge_pages_never() {
    std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
    const std::string text((std::istreambuf_iterator<char>(setting)), std::istreambuf_iterator<char>());
    return text.empty() || text.find("[never]") != std::string::npos;
}

/// The VmFlags line of the mapping of /proc/self/smaps that holds address a.
std::string flags_of_mapping_holding(std::uintptr_t a) {
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t from = 0, to = 0;
        char dash = 0;
        std::istringstream range(line);
        if (range >> std::hex >> from >> dash >> to && dash == '-') {
            inside = from <= a && a < to;
        } else if (inside && line.rfind("VmFlags:", 0) == 0) {
            return line;
        }
    }
    return "";
}

}  // namespace

TEST_CASE("the heap golem asks to keep in huge pages is advised so, and allocations land in it", "[heap]") {
    if (sanitized() || huge_pages_never()) {
        CHECK_FALSE(golem::prefer_huge_pages(64));
        return;
    }
    ::setenv("GOLEM_HUGE_PAGES", "0", 1);
    CHECK_FALSE(golem::prefer_huge_pages(64));  // turned off
    ::unsetenv("GOLEM_HUGE_PAGES");
    REQUIRE(golem::prefer_huge_pages(64));
    // 4 MiB: above glibc's default mmap threshold, below the one set
    void* block = std::malloc(4u << 20);
    REQUIRE(block != nullptr);
    // Its last byte: the block may begin in a free chunk below where the
    // heap stood, and the advice starts at the first 2 MiB boundary past
    // that (a block's middle fell short of it when the heap began just
    // past a boundary, about one start in 40).
    const auto last = reinterpret_cast<std::uintptr_t>(block) + (4u << 20) - 1;
    const std::string flags = flags_of_mapping_holding(last);
    std::free(block);
    INFO(flags);
    // "hg": the mapping is advised for huge pages (madvise(MADV_HUGEPAGE))
    CHECK(flags.find(" hg") != std::string::npos);
}
