#include "golem/diagnostics.hpp"

#include "golem/runtime.hpp"
#include "native/store.hpp"
#include "prolog.hpp"

namespace golem {

NativeStoreStatistics native_store_statistics(bool collect_garbage) {
    Runtime::instance();
    if (collect_garbage) detail::Call("golem_garbage_collect_atoms", {}, 0);
    return native::statistics();
}

}  // namespace golem
