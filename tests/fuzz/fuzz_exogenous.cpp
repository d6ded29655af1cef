// libFuzzer target: the exogenous-file reader (ScriptedExogenous::from_file)
// on the blocks world, and each program it accepts as a monitor would
// use it (sequenced as a queue does).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

#include "golem/golem.hpp"
#include "outcome_feedback.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const golem::Domain blocks = golem::Domain::load(GOLEM_SOURCE_DIR "/domains/blocks/blocks.pl");
    static const std::string file = "/tmp/golem-fuzz-exogenous-" + std::to_string(getpid()) + ".exo";
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        const auto scripted = golem::ScriptedExogenous::from_file(blocks, file);
        const auto all = golem::Program::sequence(blocks, scripted.programs());
        golem_fuzz::note_outcome("read", golem_fuzz::shape(all.paper_text()));
    } catch (const golem::Error& e) {
        golem_fuzz::note_outcome("refused", golem_fuzz::own_words(e.what(), input));
    }
    return 0;
}
