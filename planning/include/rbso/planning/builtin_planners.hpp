#pragma once
/// @file
/// Registration of the planners of planning/ in rbso::plannerRegistry().

namespace rbso {

/// Registers `bug` (Bug2 by default; `planner.variant` chooses bug0 | bug1 | bug2 | tangent) and
/// the fixed variants `bug0`, `bug1`, `bug2` and `tangent` in rbso::plannerRegistry(). Idempotent
/// and thread-safe: only the first call registers (a name a user re-registered afterwards stays
/// theirs). Each factory builds a BugPlanner from the PlannerContext.
void registerBuiltinPlanners();

}  // namespace rbso
