#pragma once
/// @file
/// Registration of the strategies shipped in strategy/.

namespace rbso {

/// Registers "rbso" (RbsoStrategy) and "random_walk" (RandomWalkStrategy) in strategyRegistry().
/// Idempotent (a second call replaces the same factories). Not thread-safe: call it once at start-up
/// before any registry lookup.
void registerBuiltinStrategies();

}  // namespace rbso
