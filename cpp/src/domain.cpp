#include "golem/domain.hpp"

#include <map>
#include <mutex>
#include <system_error>

#include "golem/error.hpp"
#include "golem/program.hpp"
#include "golem/runtime.hpp"
#include "prolog.hpp"

namespace golem {

namespace fs = std::filesystem;

struct Domain::Data {
    fs::path file;
    std::string module;
    std::vector<std::string> warnings;
    std::optional<std::string> native_problem;
};

namespace {

/// Domains loaded so far, by absolute path: a file is loaded once.
struct Registry {
    std::mutex mutex;
    std::map<std::pair<fs::path, bool>, Domain> loaded;  // by file and trust
    std::size_t count = 0;
};

Registry& registry() {
    static Registry r;
    return r;
}

std::string module_name(const fs::path& file, std::size_t n) {
    std::string name = "golem_domain_" + std::to_string(n) + "_";
    for (char c : file.stem().string()) name += (std::isalnum(static_cast<unsigned char>(c)) != 0) ? c : '_';
    return name;
}

std::vector<std::string> read_warnings(term_t list) {
    std::vector<std::string> warnings;
    detail::for_each_element(list, [&](term_t w) {
        detail::Args a(3);
        _PL_get_arg(1, w, a[0]);
        _PL_get_arg(2, w, a[1]);
        _PL_get_arg(3, w, a[2]);
        int64_t line = 0;
        if (!PL_get_int64(a[1], &line)) line = 0;
        std::string where = detail::text_of(a[0]);
        if (line > 0) where += ":" + std::to_string(line);
        warnings.push_back(where + ": " + detail::text_of(a[2]));
    });
    return warnings;
}

}  // namespace

Domain Domain::load(const fs::path& file, LoadOptions options) {
    Runtime::instance();
    std::error_code ec;
    fs::path path = fs::weakly_canonical(fs::absolute(file, ec), ec);
    if (ec) path = file;

    Registry& reg = registry();
    std::lock_guard<std::mutex> lock(reg.mutex);
    if (auto found = reg.loaded.find({path, options.trusted}); found != reg.loaded.end()) return found->second;

    auto data = std::make_shared<Data>();
    data->file = path;
    data->module = module_name(path, ++reg.count);
    {
        const detail::Call load("golem_load_domain",
                                {detail::In::atom(path.string()), detail::In::atom(data->module),
                                 detail::In::options({{"trusted", detail::In::atom(options.trusted ? "true" : "false")}})});
        data->warnings = read_warnings(load.out());
    }
    {
        const detail::Call problem("golem_native_problem", {detail::In::atom(data->module)}, 1,
                                   detail::Determinism::Semidet);
        if (problem.succeeded()) {
            data->native_problem = detail::text_of(problem.out());
            data->warnings.push_back(path.string() + ": " + *data->native_problem +
                                     "; this domain runs with the regression evaluator only");
        }
    }
    const Domain domain(std::move(data));
    reg.loaded.emplace(std::make_pair(path, options.trusted), domain);
    return domain;
}

const fs::path& Domain::file() const noexcept { return data_->file; }
const std::string& Domain::module() const noexcept { return data_->module; }
const std::vector<std::string>& Domain::warnings() const noexcept { return data_->warnings; }
const std::optional<std::string>& Domain::native_problem() const noexcept { return data_->native_problem; }

std::optional<Program> Domain::default_program() const {
    const detail::Call fetch("golem_default_program", {detail::In::atom(data_->module)}, 1, detail::Determinism::Semidet);
    if (!fetch.succeeded()) return std::nullopt;
    return Program::from_term(*this, detail::record(fetch.out()), ProgramRole::Robot);
}

std::string Domain::summary() const {
    const detail::Call fetch("golem_domain_summary", {detail::In::atom(data_->module)});
    return detail::text_of(fetch.out());
}

std::vector<std::string> Domain::drawings() const {
    const detail::Call fetch("golem_drawings", {detail::In::atom(data_->module)});
    return detail::writeqs(fetch.out());
}

}  // namespace golem
