#pragma once
/// @file
/// Registration of the allocation components shipped with rbso.

namespace rbso {

/// Registers the built-in assigners in rbso::assignerRegistry() (`hungarian`: optimal, the
/// default; `greedy`: nearest-first baseline, not optimal) and the built-in cost models in
/// rbso::costModelRegistry() (`path_length`: the default; `euclidean`: the paper's).
/// Idempotent: calling it again re-registers the same factories.
/// Thread safety: not thread-safe (the registries are not); call it before starting threads.
void registerBuiltinAllocation();

}  // namespace rbso
