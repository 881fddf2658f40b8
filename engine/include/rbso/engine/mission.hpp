#pragma once
/// @file
/// The mission engine: the RBSO loop of docs/algorithm.md §3 over the component interfaces only.
///
/// Each iteration: the strategy proposes one goal per robot, the cost model prices every
/// (robot, goal) pair (planning the paths where it plans), the assigner picks the cheapest
/// one-to-one assignment, and the robots drive their assigned paths one time step at a time,
/// reading the signal, updating their best reading (pbest) and capturing targets.
///
/// Execution and conflicts: robots move in index order within a step (index = priority); a move
/// is taken only when the robot's disc overlaps no other robot at its new position and the swept
/// disc is free of obstacles. A blocked robot advances as far as it safely can along its path
/// and otherwise waits; a robot that has made no progress for `stuckSteps` steps is reported
/// stuck for the rest of the iteration (deadlock detection) and replanned at the next one. So no
/// robot ever overlaps another or an obstacle, by construction, and the engine still counts
/// violations independently of that construction (they must stay 0).
///
/// Cost per step: expected O(N). Robot-robot checks go through a uniform grid of robot centres
/// (cells >= 2r), sensing and capture through the signal field's target grid (cells >= R), and
/// obstacle checks through a free disc kept per robot (one distance query; moves inside it need no
/// collision query, the exact FCL tests run otherwise). Each answers exactly what the all-pairs loops
/// and per-move queries answer, so trajectories do not depend on the indexing.

#include "rbso/core/allocator.hpp"
#include "rbso/core/assigner.hpp"
#include "rbso/core/collision_checker.hpp"
#include "rbso/core/cost_model.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/formats/scenario.hpp"
#include "rbso/core/strategy.hpp"

#include <cstdint>
#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace rbso {

/// A target capture.
struct CaptureEvent {
  int step = 0;    ///< the step at whose end the robot was within epsilon
  int target = 0;  ///< index into the placed targets
  int robot = 0;
  Vec2 position{0.0, 0.0};  ///< the robot's position then
};

/// A robot that failed (README "Faults"): it stays where it is for the rest of the mission.
struct FailureEvent {
  int step = 0;  ///< it did not move at this step or later
  int robot = 0;
  Vec2 position{0.0, 0.0};
  bool scheduled = true;  ///< listed in faults.failures; false: drawn at faults.failure_rate
};

/// Everything decided in one iteration (the `--trace` record of docs/algorithm.md §8).
struct IterationRecord {
  int iteration = 0;
  int step = 0;  ///< the step at the iteration's start
  /// Once a robot has failed: the live robots the iteration decided for, by row (every other vector
  /// here has one entry per live robot, and `groups` / `centers` index rows). Empty while every robot
  /// is live: row i is robot i.
  std::vector<int> robots;
  std::vector<Vec2> positions;  ///< robot positions at the iteration's start
  std::vector<Vec2> pbest;
  std::vector<double> fitness;
  std::vector<std::vector<int>> groups;
  std::vector<int> centers;
  std::vector<Vec2> goals;
  CostMatrix costs;  ///< exactly what the assigner saw (last round)
  /// rows * cols: 1 where `costs` is the planned cost, 0 where it is the cost model's lower bound
  /// (lazy allocation); every assigned entry is 1.
  std::vector<char> exact;
  std::vector<int> assignment;  ///< goal per robot
  int queries = 0;              ///< planner queries of the iteration (allocation and engine)
  int rounds = 0;               ///< assignment solves of the allocation
  int stuckRobots = 0;          ///< robots reported stuck during the iteration's execution
};

/// What one iteration's allocation cost.
struct AllocationStats {
  int queries = 0;              ///< planner queries (allocation and engine)
  int rounds = 0;               ///< assignment solves
  double assignmentTime = 0.0;  ///< s, in the assigner
  int bounds = 0;               ///< refined bounds computed (lazy allocation, Bug2)
  double boundTime = 0.0;       ///< s, computing them
};

/// The outcome of a mission.
struct RunRecord {
  std::vector<Vec2> targets;      ///< as placed
  std::vector<Vec2> robotStarts;  ///< as placed
  int steps = 0;                  ///< steps simulated
  int iterations = 0;
  std::vector<CaptureEvent> captures;  ///< in capture order
  std::vector<FailureEvent> failures;  ///< in failure order
  double pathLengthTotal = 0.0;        ///< distance driven by all robots, units
  int robotRobotCollisions = 0;        ///< overlapping pairs seen after a step (must be 0)
  int robotObstacleCollisions = 0;     ///< robot-steps in collision with an obstacle (must be 0)
  int planningQueries = 0;
  int planningFailures = 0;
  double planningTime = 0.0;                 ///< s
  int stuckEvents = 0;                       ///< robot-iterations that ended stuck
  std::vector<AllocationStats> allocations;  ///< per iteration
  /// Robot positions after every step from step 0, row-major [step][robot]; empty unless
  /// MissionOptions::recordTrajectory.
  std::vector<Vec2> trajectory;
  int targetsFound() const { return static_cast<int>(captures.size()); }
  /// The step of the k-th capture (1-based k), or nullopt when fewer were captured.
  std::optional<int> stepOfCapture(int k) const;
};

/// Options of one run (not part of the scenario: they change what is recorded, never results).
struct MissionOptions {
  /// Keep every step's positions in RunRecord::trajectory (memory: robots x steps x 16 bytes).
  bool recordTrajectory = true;
  /// Called after every step (from step 0) with the robots' positions: a trajectory streamed to
  /// disk needs no memory, whatever the mission's length.
  std::function<void(int step, const std::vector<Vec2>& positions)> onPositions;
  /// Called at the end of each iteration with its record, e.g. to write a trace.
  std::function<void(const IterationRecord&)> onIteration;
  /// Not owned; when set (by another thread or a signal handler), the mission stops at its next
  /// step by throwing rbso::Interrupted. Null: not cancellable.
  const std::atomic<bool>* cancel = nullptr;
  /// Steps without progress after which a robot is reported stuck, >= 1.
  int stuckSteps = 50;
};

/// The components a mission runs with (not owned; they must outlive the call).
struct MissionComponents {
  Strategy* strategy = nullptr;
  CostModel* costModel = nullptr;
  Assigner* assigner = nullptr;
  Planner* planner = nullptr;
  CollisionChecker* collision = nullptr;
  /// How goals are allocated; nullptr: a FullAllocator over `costModel` and `assigner`.
  Allocator* allocator = nullptr;
};

/// Runs one mission of `scenario` to the end: all targets found, T_g steps, or no live robot left.
/// Failed robots (scenario.faults) are left out of the strategy's view and the allocation.
/// Deterministic for a given scenario (seed included) and deterministic components.
/// @throws ConfigError when robots or targets cannot be placed.
RunRecord runMission(const Scenario& scenario, const MissionComponents& components,
                     const MissionOptions& options = {});

}  // namespace rbso
