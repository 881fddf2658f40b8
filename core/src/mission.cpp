#include "rbso/core/mission.hpp"

#include "rbso/core/placement.hpp"
#include "rbso/core/signal_field.hpp"

#include <algorithm>
#include <cmath>

namespace rbso {
namespace {

// Stream identifiers: each random part of a mission draws from its own generator.
constexpr std::uint64_t kStrategyStream = 0x737472617465677aULL;

struct Robot {
  Vec2 pos{0.0, 0.0};
  std::vector<Vec2> path;  // waypoints still to reach, path[next] first
  std::size_t next = 0;
  bool arrived = false;
  bool stuck = false;
  int handling = -1;  // target being handled, -1: none
  int idleSteps = 0;
  Vec2 pbestPos{0.0, 0.0};
  SignalReading pbest;
  bool busy() const { return arrived || stuck || handling >= 0; }
};

// The point `distance` further along the robot's remaining path, and the waypoints passed.
struct Advance {
  Vec2 pos;
  std::size_t next;
  std::vector<Vec2> corners;  // waypoints passed on the way (for the swept check)
  double travelled = 0.0;     // along the path
};

Advance advanceAlong(const Robot& robot, double distance) {
  Advance a{robot.pos, robot.next, {}, 0.0};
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
    a.corners.push_back(wp);
    ++a.next;
  }
  a.travelled = wanted - distance;
  return a;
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

  std::vector<Robot> robots(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Robot& robot = robots[i];
    robot.pos = placement.robotStarts[i];
    robot.pbestPos = robot.pos;
    robot.pbest = field.read(robot.pos);
  }
  auto recordPositions = [&] {
    if (!options.recordTrajectory) return;
    for (const Robot& robot : robots) record.trajectory.push_back(robot.pos);
  };
  auto allFound = [&] { return record.targetsFound() == static_cast<int>(placement.targets.size()); };

  // Reads the signal at a robot's position, updates its pbest and captures a target in reach.
  auto sense = [&](int i, int step) {
    Robot& robot = robots[i];
    const SignalReading reading = field.read(robot.pos);
    if (reading.value > robot.pbest.value) {
      robot.pbest = reading;
      robot.pbestPos = robot.pos;
    }
    if (robot.handling >= 0) return;
    const double eps = scenario.signal.captureDistance;
    for (std::size_t t = 0; t < placement.targets.size(); ++t) {
      if (captured[t] || !field.active(static_cast<int>(t))) continue;
      if ((robot.pos - placement.targets[t]).norm() <= eps) {
        captured[t] = true;
        robot.handling = static_cast<int>(t);
        record.captures.push_back({step, static_cast<int>(t), i, robot.pos});
        return;
      }
    }
  };

  auto overlapsOtherRobot = [&](int i, const Vec2& p) {
    for (int j = 0; j < n; ++j) {
      if (j != i && (robots[j].pos - p).squaredNorm() < 4.0 * r * r) return true;
    }
    return false;
  };
  auto obstacleFree = [&](const Vec2& from, const Advance& a) {
    Vec2 at = from;
    for (const Vec2& corner : a.corners) {
      if (!c.collision->sweptDiscFree(at, corner, r)) return false;
      at = corner;
    }
    return c.collision->sweptDiscFree(at, a.pos, r);
  };

  int step = 0;
  recordPositions();
  for (int i = 0; i < n; ++i) sense(i, 0);
  const int iterationBudget = std::max(1, maxSteps / stepsPerIteration);

  while (!allFound() && step < maxSteps) {
    // Decide.
    SwarmView view;
    for (const Robot& robot : robots) {
      view.pbestPositions.push_back(robot.pbestPos);
      view.pbestFitness.push_back(robot.pbest.value);
      view.positions.push_back(robot.pos);
    }
    view.iteration = record.iterations;
    view.iterationBudget = iterationBudget;
    StrategyDecision decision = c.strategy->decide(view, rng);

    // Allocate.
    CostTable table = c.costModel->costs(view.positions, decision.goals, r);
    const std::vector<int> assignment = c.assigner->assign(table.costs);
    record.planningQueries += table.queries;
    record.planningFailures += table.failures;
    record.planningTime += table.planningTime;

    // The iteration's record is assembled only for a listener (the trace): no copies otherwise.
    IterationRecord it;
    if (options.onIteration) {
      it.iteration = record.iterations;
      it.step = step;
      it.positions = view.positions;
      it.pbest = view.pbestPositions;
      it.fitness = view.pbestFitness;
      it.groups = decision.groups;
      it.centers = decision.centers;
      it.goals = decision.goals;
      it.costs = table.costs;
      it.assignment = assignment;
    }

    // Hand every robot the path behind its cost, planning only where the cost model did not.
    for (int i = 0; i < n; ++i) {
      Robot& robot = robots[i];
      robot.path.clear();
      robot.next = 0;
      robot.arrived = robot.stuck = false;
      robot.idleSteps = 0;
      const int goal = assignment[i];
      if (goal < 0) {
        robot.arrived = true;  // more robots than goals: this one stays
        continue;
      }
      PlanResult planned;
      if (const PlanResult* p = table.plan(i, goal)) {
        planned = *p;
      } else {
        planned = c.planner->plan({robot.pos, decision.goals[goal], r}, StopCondition{});
        ++record.planningQueries;
        record.planningFailures += planned.solved() ? 0 : 1;
        record.planningTime += planned.planningTime;
      }
      // An unsolved query still drives to where its path ends (closest point reached).
      robot.path = planned.path;
      if (robot.path.size() < 2) robot.arrived = true;
    }

    // Execute.
    const int iterationStart = step;
    int stuckThisIteration = 0;
    while (step < maxSteps && step - iterationStart < stepsPerIteration) {
      ++step;
      for (int i = 0; i < n; ++i) {
        Robot& robot = robots[i];
        if (robot.busy()) continue;
        Advance a = advanceAlong(robot, stepLength);
        bool moved = false;
        if (!overlapsOtherRobot(i, a.pos) && obstacleFree(robot.pos, a)) {
          moved = true;
        } else {
          // Go as far as is safe along the path (bisection on the distance), else wait.
          double lo = 0.0, hi = stepLength;
          for (int k = 0; k < 12; ++k) {
            const double mid = 0.5 * (lo + hi);
            const Advance b = advanceAlong(robot, mid);
            if (!overlapsOtherRobot(i, b.pos) && obstacleFree(robot.pos, b))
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
      // Independent count of constraint violations (paper eq. 2); zero by construction.
      for (int i = 0; i < n; ++i) {
        if (!c.collision->discFree(robots[i].pos, r)) ++record.robotObstacleCollisions;
        for (int j = i + 1; j < n; ++j) {
          if ((robots[i].pos - robots[j].pos).norm() < 2.0 * r - 1e-9) ++record.robotRobotCollisions;
        }
      }
      recordPositions();
      if (allFound()) break;
      if (std::all_of(robots.begin(), robots.end(), [](const Robot& rb) { return rb.busy(); })) break;
    }

    // End of iteration: handled targets stop broadcasting; pbest entries they produced reset.
    for (std::size_t t = 0; t < captured.size(); ++t) {
      if (captured[t]) field.setActive(static_cast<int>(t), false);
    }
    for (Robot& robot : robots) {
      robot.handling = -1;
      if (robot.pbest.source >= 0 && captured[static_cast<std::size_t>(robot.pbest.source)]) {
        robot.pbestPos = robot.pos;
        robot.pbest = field.read(robot.pos);
      }
    }
    record.stuckEvents += stuckThisIteration;
    it.stuckRobots = stuckThisIteration;
    if (options.onIteration) options.onIteration(it);
    ++record.iterations;
  }
  record.steps = step;
  return record;
}

}  // namespace rbso
