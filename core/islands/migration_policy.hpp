#pragma once
// Migration policies: which individuals of an island emigrate, and which ones the immigrants
// replace. Both are plug-ins registered by string id with a parameter schema and work on the
// fitness values alone (in population order; NaN is the worst), so they serve every genome kind.
//
// Registered: selection "best" (the k fittest, fittest first) and "random" (k distinct ones
// drawn uniformly); replacement "worst" (the k least fit, least fit first) and "random".

#include <functional>
#include <vector>

#include "core/registry.hpp"
#include "core/rng.hpp"

namespace gnp {

/// Returns k distinct population indices (k <= fitness.size()); random ones draw from `r`.
using migration_policy = std::function<std::vector<std::size_t>(const std::vector<double>& fitness,
                                                                std::size_t k, rng& r)>;

using migration_policy_registry_type = registry<migration_policy>;

/// Policies choosing the emigrants.
migration_policy_registry_type& emigrant_selection_registry();
/// Policies choosing the individuals that immigrants replace.
migration_policy_registry_type& replacement_registry();

}  // namespace gnp
