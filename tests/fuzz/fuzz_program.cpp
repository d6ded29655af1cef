// libFuzzer target: the program reader (Program::parse) on the blocks
// world.  A program that reads must print, in the paper's layout and as
// writeq writes it, text that reads back as the same program.
#include <cstddef>
#include <cstdint>
#include <string>

#include "golem/golem.hpp"
#include "outcome_feedback.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const golem::Domain blocks = golem::Domain::load(GOLEM_SOURCE_DIR "/domains/blocks/blocks.pl");
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const golem::Program program = golem::Program::parse(blocks, text);
        const golem::Program again = golem::Program::parse(blocks, program.paper_text());
        const golem::Program written = golem::Program::parse(blocks, program.to_string());
        if (again.to_string() != program.to_string() || written.to_string() != program.to_string()) __builtin_trap();
        golem_fuzz::note_outcome("read", golem_fuzz::shape(program.to_string()));
    } catch (const golem::Error& e) {
        // refused with a message: what bad input should get
        golem_fuzz::note_outcome("refused", golem_fuzz::own_words(e.what(), text));
    }
    return 0;
}
