#pragma once
// The OMPL problem rbso poses (private to planning/, included by ompl_planner.cpp only): the plane
// as a 2-D real vector space with seeded samplers and a projection, the disc robot's state validity
// (discFree) and motion validity (sweptDiscFree), the path-length objective, the goal region of a
// tree row, and the seeding that makes OMPL runs reproducible.

#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <memory>
#include <mutex>
#include <vector>

namespace rbso::ompl_detail {

namespace ob = ompl::base;
using Clock = std::chrono::steady_clock;

inline double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

inline Vec2 toVec(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1]};
}

inline void fromVec(const Vec2& p, ob::State* s) {
  double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  v[0] = p.x();
  v[1] = p.y();
}

// ---------------------------------------------------------------------------------------------
// Seeding. OMPL seeds every ompl::RNG it constructs from one process-wide generator. A run (one
// planner with its samplers) draws its seeds from its own SeedStream: whatever creates RNGs (the
// planner's construction and setup, state samplers, valid-state samplers, informed samplers, the path
// simplifier) does so under seedMutex() right after seeding the global generator from the stream.

inline std::recursive_mutex& seedMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

class SeedStream {
 public:
  explicit SeedStream(std::uint64_t base) : base_(base) {}
  /// A seed in [1, 2^31 - 1] (OMPL wants non-zero 32-bit seeds).
  std::uint32_t next() { return static_cast<std::uint32_t>(mixSeed(base_, counter_++) % 2147483646u) + 1u; }

 private:
  std::uint64_t base_;
  std::atomic<std::uint64_t> counter_{0};
};
using SeedStreamPtr = std::shared_ptr<SeedStream>;

template <class F>
auto seeded(SeedStream& seeds, F&& f) {
  std::lock_guard<std::recursive_mutex> lock(seedMutex());
  ompl::RNG::setSeed(seeds.next());
  return f();
}

// Libraries do not print: OMPL's default console handler is switched off (a handler a user installed
// stays).
inline void silenceOmpl() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (dynamic_cast<ompl::msg::OutputHandlerSTD*>(ompl::msg::getOutputHandler()) != nullptr) {
      ompl::msg::noOutputHandler();
    }
  });
}

inline std::uint64_t bits(double x) {
  std::uint64_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

inline std::uint64_t mixPoint(std::uint64_t h, const Vec2& p) {
  return mixSeed(mixSeed(h, bits(p.x())), bits(p.y()));
}

// ---------------------------------------------------------------------------------------------
// The problem: the plane, disc validity, swept-disc motions.

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class PlaneSpace : public ob::RealVectorStateSpace {
 public:
  explicit PlaneSpace(SeedStreamPtr seeds) : RealVectorStateSpace(2), seeds_(std::move(seeds)) {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return seeded(*seeds_, [this]() -> ob::StateSamplerPtr {
      return std::make_shared<SeededSampler>(this, seeds_->next());
    });
  }

 private:
  SeedStreamPtr seeds_;
};

// The identity projection with explicit bounds and cells (OMPL 1.5's RealVectorIdentityProjection
// trips an Eigen assertion in Debian's build: ProjEST, KPIECE, SBL, PDST, ... use projections).
class PlaneProjection : public ob::ProjectionEvaluator {
 public:
  explicit PlaneProjection(const ob::StateSpace* space) : ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override {}
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    projection(0) = v[0];
    projection(1) = v[1];
  }
};

class DiscValidity : public ob::StateValidityChecker {
 public:
  DiscValidity(const ob::SpaceInformationPtr& si, const CollisionChecker* checker, double r)
      : StateValidityChecker(si), checker_(checker), r_(r) {}
  bool isValid(const ob::State* state) const override { return checker_->discFree(toVec(state), r_); }

 private:
  const CollisionChecker* checker_;
  double r_;
};

class SweptDiscMotion : public ob::MotionValidator {
 public:
  SweptDiscMotion(const ob::SpaceInformationPtr& si, const CollisionChecker* checker, double r)
      : MotionValidator(si), checker_(checker), r_(r) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return checker_->sweptDiscFree(toVec(s1), toVec(s2), r_);
  }
  // The free prefix by bisection (sweeps of prefixes are monotone: a prefix of a free sweep is free).
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    const Vec2 a = toVec(s1), b = toVec(s2);
    if (checker_->sweptDiscFree(a, b, r_)) return true;
    double lo = 0.0, hi = 1.0;
    if (checker_->discFree(a, r_)) {
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (checker_->sweptDiscFree(a, a + mid * (b - a), r_) ? lo : hi) = mid;
      }
    }
    if (lastValid.first != nullptr) fromVec(a + lo * (b - a), lastValid.first);
    lastValid.second = lo;
    return false;
  }

 private:
  const CollisionChecker* checker_;
  double r_;
};

class LengthObjective : public ob::PathLengthOptimizationObjective {
 public:
  LengthObjective(const ob::SpaceInformationPtr& si, SeedStreamPtr seeds)
      : PathLengthOptimizationObjective(si), seeds_(std::move(seeds)) {}
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int maxCalls) const override {
    return seeded(*seeds_,
                  [&] { return PathLengthOptimizationObjective::allocInformedStateSampler(pdef, maxCalls); });
  }

 private:
  SeedStreamPtr seeds_;
};

// A tree row's goal: never satisfied (the tree grows for the whole budget), but sampleable at the
// row's goals so goal-biased planners grow towards them. Each sample is moved off its goal by a
// fixed pseudo-random offset below 1e-6 units (the k-th sample's, by k): RRT* and its kin add a
// new motion every time a goal already in the tree is sampled again, and OMPL's GNAT breaks the
// exact distance ties among such duplicates by pointer address, so runs with the same seed
// differed. Routes still end exactly at the goals (LazyGraph::routes connects them).
class RowGoal : public ob::GoalSampleableRegion {
 public:
  RowGoal(const ob::SpaceInformationPtr& si, std::vector<Vec2> goals)
      : GoalSampleableRegion(si), goals_(std::move(goals)) {}
  double distanceGoal(const ob::State* state) const override {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& g : goals_) best = std::min(best, (toVec(state) - g).norm());
    return best;
  }
  bool isSatisfied(const ob::State* /*state*/) const override { return false; }
  bool isSatisfied(const ob::State* state, double* distance) const override {
    if (distance != nullptr) *distance = distanceGoal(state);
    return false;
  }
  void sampleGoal(ob::State* state) const override {
    const std::size_t k = next_++;
    const std::uint64_t h = mixSeed(0x676f616c, k);
    const double jx = (static_cast<double>(h & 0xffffffu) / 16777216.0 - 0.5) * 1e-6;
    const double jy = (static_cast<double>((h >> 24) & 0xffffffu) / 16777216.0 - 0.5) * 1e-6;
    fromVec(goals_[k % goals_.size()] + Vec2(jx, jy), state);
  }
  unsigned int maxSampleCount() const override { return static_cast<unsigned int>(goals_.size()); }

 private:
  std::vector<Vec2> goals_;
  mutable std::atomic<std::size_t> next_{0};  // prrt samples from several threads
};

// One planner run: its seeds, problem and planner.
struct Run {
  SeedStreamPtr seeds;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
};

// Stops at `deadline` (at most the stop condition's), after `iterations` polls when > 0, or when the
// stop condition is cancelled.
inline ob::PlannerTerminationCondition makePtc(const StopCondition& stop, Clock::time_point deadline,
                                               int iterations) {
  auto count = std::make_shared<std::atomic<long long>>(0);
  return ob::PlannerTerminationCondition([stop, deadline, iterations, count] {
    if (iterations > 0 && count->fetch_add(1) >= iterations) return true;
    return stop.cancelled() || Clock::now() >= deadline;
  });
}

}  // namespace rbso::ompl_detail
