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
    std::map<fs::path, std::shared_ptr<const Domain::Data>> loaded;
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

Domain Domain::load(const fs::path& file) {
    Runtime::instance();
    std::error_code ec;
    fs::path path = fs::weakly_canonical(fs::absolute(file, ec), ec);
    if (ec) path = file;

    Registry& reg = registry();
    std::lock_guard<std::mutex> lock(reg.mutex);
    if (auto found = reg.loaded.find(path); found != reg.loaded.end()) return Domain(found->second);

    auto data = std::make_shared<Data>();
    data->file = path;
    data->module = module_name(path, ++reg.count);
    {
        detail::Frame frame;
        detail::Args a(3);
        detail::put_atom(a[0], path.string());
        detail::put_atom(a[1], data->module);
        static predicate_t load = detail::predicate("golem_embedding", "golem_load_domain", 3);
        detail::call_det(load, a.base(), "loading a domain");
        data->warnings = read_warnings(a[2]);
    }
    {
        detail::Frame frame;
        detail::Args a(2);
        detail::put_atom(a[0], data->module);
        static predicate_t problem = detail::predicate("golem_embedding", "golem_native_problem", 2);
        if (detail::call_once(problem, a.base())) {
            data->native_problem = detail::text_of(a[1]);
            data->warnings.push_back(path.string() + ": " + *data->native_problem +
                                     "; this domain runs with the regression evaluator only");
        }
    }
    reg.loaded.emplace(path, data);
    return Domain(std::move(data));
}

const fs::path& Domain::file() const noexcept { return data_->file; }
const std::string& Domain::module() const noexcept { return data_->module; }
const std::vector<std::string>& Domain::warnings() const noexcept { return data_->warnings; }
const std::optional<std::string>& Domain::native_problem() const noexcept { return data_->native_problem; }

std::optional<Program> Domain::default_program() const {
    Runtime::instance();
    detail::Frame frame;
    detail::Args a(2);
    detail::put_atom(a[0], data_->module);
    static predicate_t fetch = detail::predicate("golem_embedding", "golem_default_program", 2);
    if (!detail::call_once(fetch, a.base())) return std::nullopt;
    return Program::from_term(*this, detail::record(a[1]), ProgramRole::Robot);
}

}  // namespace golem
