#include "rbso/engine/mission.hpp"

#include "rbso/core/error.hpp"
#include "rbso/engine/placement.hpp"
#include "rbso/core/parallel.hpp"
#include "rbso/core/signal_field.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace rbso {
namespace {

// Stream identifiers: each random part of a mission draws from its own generator.
constexpr std::uint64_t kStrategyStream = 0x737472617465677aULL;
constexpr std::uint64_t kFailureStream = 0x6661696c75726573ULL;
constexpr std::uint64_t kNoiseStream = 0x6e6f697365736565ULL;
// From this many robots on, the violation count runs beside the moves on a second thread (StepAudit).
// Below it, waking the thread for each iteration cost more than the count (the paper's 20 robots ran
// 7% slower that way, 0.0285 -> 0.0307 s, medians of 16 runs), so the mission counts each step
// itself there, with the robot grid its moves keep.
constexpr int kCountBesideFrom = 64;

struct Robot {
  Vec2 pos{0.0, 0.0};
  std::vector<Vec2> path;  // waypoints still to reach, path[next] first
  std::size_t next = 0;
  bool arrived = false;
  bool stuck = false;
  bool failed = false;  // for good: it neither moves nor senses again
  int handling = -1;    // target being handled, -1: none
  int idleSteps = 0;
  Vec2 pbestPos{0.0, 0.0};
  SignalReading pbest;
  double reading = 0.0;  // the latest, at pos
  bool busy() const { return failed || arrived || stuck || handling >= 0; }
};

// The point `distance` further along the robot's remaining path.
struct Advance {
  Vec2 pos;
  std::size_t next;        // the first waypoint not passed
  double travelled = 0.0;  // along the path
};

Advance advanceAlong(const Robot& robot, double distance) {
  Advance a{robot.pos, robot.next, 0.0};
  const double wanted = distance;
  while (a.next < robot.path.size()) {
    const Vec2& wp = robot.path[a.next];
    const double gap = (wp - a.pos).norm();
    if (gap > distance) {
      a.pos += (wp - a.pos) * (distance / gap);
      a.travelled = wanted;
      return a;
    }
    distance -= gap;
    a.pos = wp;
    ++a.next;
  }
  a.travelled = wanted - distance;
  return a;
}

// Robot centres in a uniform grid of cells of side >= 2r (at most ~4M cells), so that every robot
// closer than 2r to a point lies in the 3 x 3 cells around it. Doubly linked lists per cell: a
// move is O(1).
class RobotGrid {
 public:
  RobotGrid(const Rect& bounds, double r, int robots)
      : origin_(bounds.min),
        // A hair over 2r, so that rounding in the cell index can never put two discs closer than
        // 2r two cells apart.
        cell_(std::max({2.0 * r, bounds.width() / 2000.0, bounds.height() / 2000.0}) * (1.0 + 1e-9)),
        cellsX_(static_cast<long>(std::floor(bounds.width() / cell_)) + 1),
        cellsY_(static_cast<long>(std::floor(bounds.height() / cell_)) + 1),
        head_(static_cast<std::size_t>(cellsX_ * cellsY_), -1),
        next_(static_cast<std::size_t>(robots), -1),
        prev_(static_cast<std::size_t>(robots), -1),
        cellOf_(static_cast<std::size_t>(robots), 0) {}

  void insert(int i, const Vec2& p) {
    const long c = cellIndex(p);
    cellOf_[i] = c;
    prev_[i] = -1;
    next_[i] = head_[c];
    if (head_[c] >= 0) prev_[head_[c]] = i;
    head_[c] = i;
  }
  void move(int i, const Vec2& to) {
    if (cellIndex(to) == cellOf_[i]) return;
    if (prev_[i] >= 0)
      next_[prev_[i]] = next_[i];
    else
      head_[cellOf_[i]] = next_[i];
    if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
    insert(i, to);
  }
  // Calls f(j) for the robots in the 3 x 3 cells around p until f returns true; returns whether it did.
  template <class F>
  bool anyNear(const Vec2& p, F&& f) const {
    const long cx = axis(p.x() - origin_.x(), cellsX_), cy = axis(p.y() - origin_.y(), cellsY_);
    for (long y = std::max(0L, cy - 1); y <= std::min(cellsY_ - 1, cy + 1); ++y) {
      for (long x = std::max(0L, cx - 1); x <= std::min(cellsX_ - 1, cx + 1); ++x) {
        for (int j = head_[static_cast<std::size_t>(y * cellsX_ + x)]; j >= 0; j = next_[j]) {
          if (f(j)) return true;
        }
      }
    }
    return false;
  }

 private:
  long axis(double offset, long cells) const {
    return static_cast<long>(std::clamp(std::floor(offset / cell_), 0.0, static_cast<double>(cells - 1)));
  }
  long cellIndex(const Vec2& p) const {
    return axis(p.y() - origin_.y(), cellsY_) * cellsX_ + axis(p.x() - origin_.x(), cellsX_);
  }

  Vec2 origin_;
  double cell_;
  long cellsX_, cellsY_;
  std::vector<int> head_, next_, prev_;
  std::vector<long> cellOf_;
};

// The independent obstacle count's disc tests. Per robot, a disc known to be free of obstacles and
// inside the bounds (centre and clearance from one distance query): a position whose disc lies in
// it needs no collision query. A conservative shortcut (the exact test runs whenever the ball does
// not settle it, and a robot that has not moved keeps its last answer), so the count is that of
// the exact tests. The margin keeps the shortcut away from the last digits of FCL's distance.
class FreeBalls {
 public:
  FreeBalls(const CollisionChecker& checker, int robots, double r, double stepLength)
      : checker_(checker),
        bounds_(checker.world().bounds),
        r_(r),
        step_(stepLength),
        balls_(static_cast<std::size_t>(robots)) {}

  bool discFree(int i, const Vec2& p) {
    if (inside(i, p)) return true;
    Ball& b = balls_[static_cast<std::size_t>(i)];
    if (b.answeredAt != p) {
      b.answeredAt = p;
      b.answer = checker_.discFree(p, r_);
    }
    return b.answer;
  }
  // Re-centres robot i's ball at p when it has moved far enough for a new one to pay off.
  void refresh(int i, const Vec2& p) {
    Ball& b = balls_[static_cast<std::size_t>(i)];
    const double slack = b.radius - r_;
    const double moved = (p - b.center).norm();
    // A useful ball is renewed when the robot is half-way to its rim; near obstacles, where balls
    // are too small to carry a step, only every 8 steps of travel (bounded distance queries).
    if (b.valid && moved < (slack > 4.0 * step_ ? 0.5 * slack : 8.0 * step_)) return;
    const double toBounds = std::min(
        {p.x() - bounds_.min.x(), bounds_.max.x() - p.x(), p.y() - bounds_.min.y(), bounds_.max.y() - p.y()});
    b.center = p;
    b.radius = std::min(checker_.obstacleDistance(p), toBounds);
    b.radius -= 1e-3 * r_ + 1e-6 * std::abs(b.radius);  // margin
    b.valid = true;
  }

 private:
  struct Ball {
    Vec2 center{0.0, 0.0};
    double radius = -1.0;
    bool valid = false;
    // The last exact test of a disc outside the ball (NaN: none yet, equal to no position).
    Vec2 answeredAt{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    bool answer = false;
  };
  bool inside(int i, const Vec2& p) const {
    const Ball& b = balls_[static_cast<std::size_t>(i)];
    return b.valid && (p - b.center).norm() + r_ <= b.radius;
  }

  const CollisionChecker& checker_;
  Rect bounds_;
  double r_, step_;
  std::vector<Ball> balls_;
};

// The independent count of constraint violations (paper eq. 2) over the positions after each step,
// with a robot grid and free balls of its own, so that it can run beside the next step's moves.
class ViolationCount {
 public:
  ViolationCount(const CollisionChecker& checker, const Rect& bounds, double r, double stepLength,
                 const std::vector<Vec2>& positions)
      : r_(r),
        grid_(bounds, r, static_cast<int>(positions.size())),
        balls_(checker, static_cast<int>(positions.size()), r, stepLength) {
    for (int i = 0; i < static_cast<int>(positions.size()); ++i) {
      grid_.insert(i, positions[static_cast<std::size_t>(i)]);
      balls_.refresh(i, positions[static_cast<std::size_t>(i)]);
    }
  }

  // Counts the overlaps of one step's positions (robot i at p[i]), with this count's own grid.
  void add(const std::vector<Vec2>& p) {
    const int n = static_cast<int>(p.size());
    for (int i = 0; i < n; ++i) grid_.move(i, p[static_cast<std::size_t>(i)]);
    add(
        n, [&](int i) -> const Vec2& { return p[static_cast<std::size_t>(i)]; }, grid_);
  }
  // The same on the mission's thread: robot i at position(i), with the mission's grid of them.
  template <class PositionOf>
  void add(int n, const PositionOf& position, const RobotGrid& grid) {
    for (int i = 0; i < n; ++i) {
      const Vec2& at = position(i);
      balls_.refresh(i, at);
      if (!balls_.discFree(i, at)) ++robotObstacle;
      grid.anyNear(at, [&](int j) {
        if (j > i && (at - position(j)).norm() < 2.0 * r_ - 1e-9) ++robotRobot;
        return false;
      });
    }
  }

  int robotRobot = 0;     // overlapping pairs, summed over the steps
  int robotObstacle = 0;  // robots overlapping an obstacle, summed over the steps

 private:
  double r_;
  RobotGrid grid_;
  FreeBalls balls_;
};

// Hands each step's positions to a ViolationCount that counts them on a second thread while the
// mission moves on: the count is a sum over the steps, so when it is taken changes nothing. Steps
// wait in a ring of kSlots; when it is full (no second thread, or a slow one), the mission's
// thread counts the oldest itself, so it never waits for the other thread and cannot deadlock.
// The count itself takes turns under a mutex (uncontended but for those full moments).
class StepAudit {
 public:
  StepAudit(ViolationCount& count, int robots)
      : count_(count), slots_(kSlots, std::vector<Vec2>(static_cast<std::size_t>(robots))) {}

  // The mission's thread: one step's positions.
  void publish(const std::vector<Robot>& robots) {
    const long step = published_.load(std::memory_order_relaxed);
    while (step - consumed_.load(std::memory_order_acquire) >= kSlots) countNext();
    std::vector<Vec2>& slot = slots_[static_cast<std::size_t>(step % kSlots)];
    for (std::size_t i = 0; i < robots.size(); ++i) slot[i] = robots[i].pos;
    published_.store(step + 1, std::memory_order_release);
  }
  // The mission's thread: no more steps in this phase.
  void close() { closed_.store(true, std::memory_order_release); }
  // The second thread: counts until close(), then what is left.
  void countUntilClosed() {
    for (;;) {
      if (countNext()) continue;
      if (closed_.load(std::memory_order_acquire)) break;
      std::this_thread::yield();
    }
    while (countNext()) {
    }
  }
  // After both threads: counts what is left and opens the next phase.
  void finish() {
    while (countNext()) {
    }
    closed_.store(false, std::memory_order_relaxed);
  }

 private:
  static constexpr long kSlots = 64;

  // Counts the oldest step not counted; false when there is none.
  bool countNext() {
    std::lock_guard<std::mutex> lock(counting_);
    const long step = consumed_.load(std::memory_order_relaxed);
    if (step == published_.load(std::memory_order_acquire)) return false;
    count_.add(slots_[static_cast<std::size_t>(step % kSlots)]);
    consumed_.store(step + 1, std::memory_order_release);
    return true;
  }

  ViolationCount& count_;
  std::vector<std::vector<Vec2>> slots_;
  std::atomic<long> published_{0}, consumed_{0};
  std::atomic<bool> closed_{false};
  std::mutex counting_;
};

// An allocator's answer must fit the iteration (a plug-in allocator could get this wrong).
// Its plans are driven without an obstacle test of their own (see runMission), so each must be a
// planner's answer from the robot's position (the contract checked the rest).
void checkAllocation(const Allocation& a, const std::vector<Vec2>& positions, int goals) {
  const int robots = static_cast<int>(positions.size());
  const std::size_t cells = static_cast<std::size_t>(robots) * static_cast<std::size_t>(goals);
  if (static_cast<int>(a.assignment.size()) != robots || static_cast<int>(a.plans.size()) != robots ||
      a.exact.size() != cells || a.costs.rows != robots || a.costs.cols != goals ||
      a.costs.values.size() != cells) {
    throw Error("mission: the allocator's answer does not fit " + std::to_string(robots) + " robots and " +
                std::to_string(goals) + " goals");
  }
  for (int goal : a.assignment) {
    if (goal < -1 || goal >= goals)
      throw Error("mission: the allocator assigned goal " + std::to_string(goal));
  }
  for (int k = 0; k < robots; ++k) {
    const auto& plan = a.plans[static_cast<std::size_t>(k)];
    if (plan && (plan->path.empty() || plan->path.front() != positions[static_cast<std::size_t>(k)])) {
      throw Error("mission: the allocator's plan for robot row " + std::to_string(k) +
                  " does not start at the robot's position");
    }
  }
}

}  // namespace

std::optional<int> RunRecord::stepOfCapture(int k) const {
  if (k < 1 || k > static_cast<int>(captures.size())) return std::nullopt;
  return captures[static_cast<std::size_t>(k - 1)].step;
}

RunRecord runMission(const Scenario& scenario, const MissionComponents& c, const MissionOptions& options) {
  const Placement placement = placeEntities(scenario);
  const int n = scenario.swarm.robots;
  const double r = scenario.swarm.radius;
  const double stepLength = scenario.swarm.speed * scenario.mission.dt;
  const int maxSteps = scenario.mission.maxSteps;
  const int stepsPerIteration = scenario.mission.maxStepsPerIteration;

  RunRecord record;
  record.targets = placement.targets;
  record.robotStarts = placement.robotStarts;
  SignalField field(scenario.signal, placement.targets);
  std::vector<bool> captured(placement.targets.size(), false);
  Rng rng(mixSeed(scenario.seed, kStrategyStream));
  // Faults draw from streams of their own, and only when enabled: without faults a mission is
  // exactly what it was before they existed.
  const FaultsConfig& faults = scenario.faults;
  Rng failureRng(mixSeed(scenario.seed, kFailureStream));
  Rng noiseRng(mixSeed(scenario.seed, kNoiseStream));
  auto read = [&](const Vec2& p) {
    SignalReading reading = field.read(p);
    if (faults.sensorNoise > 0.0) reading.value += faults.sensorNoise * noiseRng.normal();
    return reading;
  };

  std::vector<Robot> robots(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Robot& robot = robots[i];
    robot.pos = placement.robotStarts[i];
    robot.pbestPos = robot.pos;
    robot.pbest = read(robot.pos);
    robot.reading = robot.pbest.value;
  }
  // Scheduled failures by step, then robot (a robot is listed at most once).
  std::vector<ScheduledFailure> schedule = faults.failures;
  std::sort(schedule.begin(), schedule.end(), [](const ScheduledFailure& a, const ScheduledFailure& b) {
    return a.step != b.step ? a.step < b.step : a.robot < b.robot;
  });
  std::size_t nextScheduled = 0;
  int liveRobots = n;
  auto fail = [&](int i, int atStep, bool scheduled) {
    Robot& robot = robots[i];
    if (robot.failed) return;
    robot.failed = true;
    robot.path.clear();
    --liveRobots;
    record.failures.push_back({atStep, i, robot.pos, scheduled});
  };
  // The failures of `atStep`, before its moves: scheduled ones, then one draw per live robot.
  auto applyFailures = [&](int atStep) {
    for (; nextScheduled < schedule.size() && schedule[nextScheduled].step <= atStep; ++nextScheduled) {
      fail(schedule[nextScheduled].robot, atStep, true);
    }
    if (faults.failureRate <= 0.0 || atStep == 0) return;
    for (int i = 0; i < n; ++i) {
      if (!robots[i].failed && failureRng.uniform() < faults.failureRate) fail(i, atStep, false);
    }
  };
  int recordedSteps = 0;
  std::vector<Vec2> positions;
  auto recordPositions = [&] {
    if (options.onPositions) {
      positions.clear();
      for (const Robot& robot : robots) positions.push_back(robot.pos);
      options.onPositions(recordedSteps, positions);
    }
    ++recordedSteps;
    if (!options.recordTrajectory) return;
    for (const Robot& robot : robots) record.trajectory.push_back(robot.pos);
  };
  auto allFound = [&] { return record.targetsFound() == static_cast<int>(placement.targets.size()); };

  // Reads the signal at a robot's position, updates its pbest and captures a target in reach.
  const bool captureGivesSignal = field.captureThreshold() > 0.0;  // false only if exp() underflows
  auto sense = [&](int i, int step) {
    Robot& robot = robots[i];
    if (robot.failed) return;
    const SignalReading reading = read(robot.pos);
    robot.reading = reading.value;
    if (reading.value > robot.pbest.value) {
      robot.pbest = reading;
      robot.pbestPos = robot.pos;
    }
    if (robot.handling >= 0) return;
    // An active target within epsilon gives at least captureThreshold() > 0, so a reading with no
    // source has none (most positions, away from every target: 0.4 s of the 1,000-robot run).
    if (reading.source < 0 && captureGivesSignal) return;
    // The first target in index order within epsilon (<= R, so among the field's candidates).
    const double eps = scenario.signal.captureDistance;
    int hit = -1;
    field.forEachCandidate(robot.pos, [&](int t) {
      if (hit >= 0 || captured[static_cast<std::size_t>(t)] || !field.active(t)) return;
      if ((robot.pos - placement.targets[static_cast<std::size_t>(t)]).norm() <= eps) hit = t;
    });
    if (hit >= 0) {
      captured[static_cast<std::size_t>(hit)] = true;
      robot.handling = hit;
      record.captures.push_back({step, hit, i, robot.pos});
    }
  };

  // Indexed execution: robot-robot checks through the robot grid, the obstacle count through each
  // robot's free ball, sensing through the field's target grid. Each answers exactly what the
  // all-pairs loops and per-position collision queries answer. A move needs no obstacle test: it
  // stays on the robot's path, which the planner contract checked (or built) free (core/planner.hpp,
  // step 4); the count below would report a planner that broke it.
  RobotGrid grid(scenario.world.bounds, r, n);
  for (int i = 0; i < n; ++i) grid.insert(i, robots[i].pos);
  std::vector<Vec2> starts;
  for (const Robot& robot : robots) starts.push_back(robot.pos);
  ViolationCount violations(*c.collision, scenario.world.bounds, r, stepLength, starts);
  // The count runs beside the moves where there is a second thread for it and enough to count.
  std::optional<StepAudit> audit;
  if (n >= kCountBesideFrom && threadBudget() >= 2) audit.emplace(violations, n);
  auto overlapsOtherRobot = [&](int i, const Vec2& p) {
    return grid.anyNear(p, [&](int j) { return j != i && (robots[j].pos - p).squaredNorm() < 4.0 * r * r; });
  };
  std::unique_ptr<FullAllocator> fullAllocator;
  if (c.allocator == nullptr) fullAllocator = std::make_unique<FullAllocator>(*c.costModel, *c.assigner);
  Allocator& allocator = c.allocator != nullptr ? *c.allocator : *fullAllocator;

  int step = 0;
  c.strategy->reset();
  applyFailures(0);
  recordPositions();
  for (int i = 0; i < n; ++i) sense(i, 0);
  const int iterationBudget = std::max(1, maxSteps / stepsPerIteration);

  while (!allFound() && step < maxSteps && liveRobots > 0) {
    // Decide, for the live robots only (row k of the decision is robot live[k]).
    SwarmView view;
    for (int i = 0; i < n; ++i) {
      const Robot& robot = robots[i];
      if (robot.failed) continue;
      view.robots.push_back(i);
      view.pbestPositions.push_back(robot.pbestPos);
      view.pbestFitness.push_back(robot.pbest.value);
      view.positions.push_back(robot.pos);
      view.fitness.push_back(robot.reading);
    }
    const std::vector<int>& live = view.robots;
    const int rows = static_cast<int>(live.size());
    view.iteration = record.iterations;
    view.iterationBudget = iterationBudget;
    StrategyDecision decision = c.strategy->decide(view, rng);

    // Allocate (a strategy that assigned its goals itself is not second-guessed).
    if (decision.assigned && decision.goals.size() != live.size()) {
      throw Error("mission: the strategy assigned " + std::to_string(decision.goals.size()) + " goals to " +
                  std::to_string(live.size()) + " robots");
    }
    Allocation allocation;
    if (decision.assigned) {
      allocation.assignment.resize(live.size());
      for (std::size_t k = 0; k < live.size(); ++k) allocation.assignment[k] = static_cast<int>(k);
      allocation.plans.resize(live.size());  // no costs: the trace's `costs` is empty
    } else {
      allocation = allocator.allocate(view.positions, decision.goals, r);
      checkAllocation(allocation, view.positions, static_cast<int>(decision.goals.size()));
    }
    const std::vector<int>& assignment = allocation.assignment;
    record.planningQueries += allocation.queries;
    record.planningFailures += allocation.failures;
    record.planningTime += allocation.planningTime;
    AllocationStats stats{allocation.queries, allocation.rounds, allocation.assignmentTime, allocation.bounds,
                          allocation.boundTime};

    // The iteration's record is assembled only for a listener (the trace): no copies otherwise.
    IterationRecord it;
    if (options.onIteration) {
      it.iteration = record.iterations;
      it.step = step;
      if (rows < n) it.robots = live;
      it.positions = view.positions;
      it.pbest = view.pbestPositions;
      it.fitness = view.pbestFitness;
      it.groups = decision.groups;
      it.centers = decision.centers;
      it.goals = decision.goals;
      it.costs = std::move(allocation.costs);
      it.exact = std::move(allocation.exact);
      it.assignment = assignment;
      it.rounds = allocation.rounds;
    }

    // Hand every robot the path behind its cost, planning only where the cost model did not.
    for (int k = 0; k < rows; ++k) {
      Robot& robot = robots[live[k]];
      robot.path.clear();
      robot.next = 0;
      robot.arrived = robot.stuck = false;
      robot.idleSteps = 0;
      const int goal = assignment[k];
      if (goal < 0) {
        robot.arrived = true;  // more robots than goals: this one stays
        continue;
      }
      PlanResult planned;
      if (allocation.plans[static_cast<std::size_t>(k)]) {
        planned = std::move(*allocation.plans[static_cast<std::size_t>(k)]);
      } else {
        planned = c.planner->plan({robot.pos, decision.goals[goal], r}, StopCondition{});
        ++record.planningQueries;
        ++stats.queries;
        record.planningFailures += planned.solved() ? 0 : 1;
        record.planningTime += planned.planningTime;
      }
      // An unsolved query still drives to where its path ends (closest point reached).
      robot.path = planned.path;
      if (robot.path.size() < 2) robot.arrived = true;
    }

    // Execute (and, with an audit, count the steps done on a second thread meanwhile).
    const int iterationStart = step;
    int stuckThisIteration = 0;
    const auto execute = [&] {
      while (step < maxSteps && step - iterationStart < stepsPerIteration) {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
          throw Interrupted("the mission was interrupted at step " + std::to_string(step));
        }
        ++step;
        applyFailures(step);
        for (int i = 0; i < n; ++i) {
          Robot& robot = robots[i];
          if (robot.busy()) continue;
          Advance a = advanceAlong(robot, stepLength);
          bool moved = false;
          if (!overlapsOtherRobot(i, a.pos)) {
            moved = true;
          } else {
            // Go as far as is safe along the path (bisection on the distance), else wait.
            double lo = 0.0, hi = stepLength;
            for (int k = 0; k < 12; ++k) {
              const double mid = 0.5 * (lo + hi);
              const Advance b = advanceAlong(robot, mid);
              if (!overlapsOtherRobot(i, b.pos))
                lo = mid;
              else
                hi = mid;
            }
            if (lo > 1e-6) {
              a = advanceAlong(robot, lo);
              moved = true;
            }
          }
          if (moved) {
            record.pathLengthTotal += a.travelled;
            grid.move(i, a.pos);
            robot.pos = a.pos;
            robot.next = a.next;
            robot.idleSteps = 0;
            if (robot.next >= robot.path.size()) robot.arrived = true;
          } else if (++robot.idleSteps >= options.stuckSteps) {
            robot.stuck = true;
            ++stuckThisIteration;
          }
          sense(i, step);
        }
        // The independent count of violations (paper eq. 2); zero by construction.
        if (audit) {
          audit->publish(robots);
        } else {
          violations.add(
              n, [&](int k) -> const Vec2& { return robots[k].pos; }, grid);
        }
        recordPositions();
        if (allFound()) break;
        if (std::all_of(robots.begin(), robots.end(), [](const Robot& rb) { return rb.busy(); })) break;
      }
    };
    if (audit) {
      parallelInvokeBeside(
          threadBudget(),
          [&] {
            try {
              execute();
            } catch (...) {
              audit->close();
              throw;
            }
            audit->close();
          },
          [&] { audit->countUntilClosed(); });
      audit->finish();
    } else {
      execute();
    }

    // End of iteration: handled targets stop broadcasting; pbest entries they produced reset.
    for (std::size_t t = 0; t < captured.size(); ++t) {
      if (captured[t]) field.setActive(static_cast<int>(t), false);
    }
    for (Robot& robot : robots) {
      robot.handling = -1;
      if (!robot.failed && robot.pbest.source >= 0 &&
          captured[static_cast<std::size_t>(robot.pbest.source)]) {
        robot.pbestPos = robot.pos;
        robot.pbest = read(robot.pos);
      }
    }
    record.stuckEvents += stuckThisIteration;
    record.allocations.push_back(stats);
    it.stuckRobots = stuckThisIteration;
    it.queries = stats.queries;
    if (options.onIteration) options.onIteration(it);
    ++record.iterations;
  }
  record.steps = step;
  record.robotRobotCollisions = violations.robotRobot;
  record.robotObstacleCollisions = violations.robotObstacle;
  return record;
}

}  // namespace rbso
