#include "golem/diagnostics.hpp"

#include "golem/runtime.hpp"
#include "native/store.hpp"
#include "prolog.hpp"

namespace golem {

NativeStoreStatistics native_store_statistics(bool collect_garbage) {
    Runtime::instance();
    if (collect_garbage) {
        detail::Frame frame;
        static predicate_t agc = detail::predicate("system", "garbage_collect_atoms", 0);
        detail::call_det(agc, PL_new_term_refs(0), "collecting atoms");
    }
    const native::StoreStatistics s = native::statistics();
    return {s.live_nodes, s.created_nodes, s.live_lists, s.computed_lists};
}

}  // namespace golem
