// Coverage feedback for the fuzz targets from what libFuzzer cannot see:
// how Prolog handled an input.
//
// libswipl is not instrumented, so to libFuzzer every input that golem's
// Prolog code reads, refuses or loads in a different way looks the same,
// and it keeps almost nothing in its corpus.  Here each outcome (an error
// message's wording, or the shape of what was accepted) sets one of 4,096
// extra counters that libFuzzer reads as coverage, so an input with a new
// kind of outcome is kept and mutated further.  Words that come from the
// input itself (names, numbers) are left out of the wording, so that
// `unknown action zz1(a)` and `unknown action zz2(a)` are one outcome.
#pragma once

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace golem_fuzz {

// libFuzzer treats this section as extra coverage counters (Linux).
__attribute__((used, section("__libfuzzer_extra_counters"))) inline std::uint8_t outcome_counters[4096];

/// The words of `text` (runs of letters) that `input` does not contain,
/// joined by spaces: the wording that golem, not the input, chose.
inline std::string own_words(std::string_view text, std::string_view input) {
    std::string words;
    std::size_t i = 0;
    while (i < text.size()) {
        if (!std::isalpha(static_cast<unsigned char>(text[i]))) {
            ++i;
            continue;
        }
        std::size_t end = i;
        while (end < text.size() && std::isalpha(static_cast<unsigned char>(text[end]))) ++end;
        const std::string_view word = text.substr(i, end - i);
        if (input.find(word) == std::string_view::npos) {
            if (!words.empty()) words += ' ';
            words.append(word);
        }
        i = end;
    }
    return words;
}

/// The punctuation of `text` (its shape without names), at most 64 marks.
inline std::string shape(std::string_view text) {
    std::string marks;
    for (char c : text)
        if (std::ispunct(static_cast<unsigned char>(c)) && marks.size() < 64) marks += c;
    return marks;
}

/// Notes one outcome, named by `kind` and `detail`.
inline void note_outcome(std::string_view kind, std::string_view detail) {
    if (std::getenv("GOLEM_FUZZ_SHOW"))
        std::fprintf(stderr, "OUTCOME %.*s | %.*s\n", int(kind.size()), kind.data(), int(detail.size()), detail.data());
    std::uint32_t h = 2166136261u;  // FNV-1a
    for (std::string_view part : {kind, std::string_view("\n"), detail})
        for (char c : part) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    std::uint8_t& counter = outcome_counters[h % sizeof outcome_counters];
    if (counter < 255) ++counter;
}

}  // namespace golem_fuzz
