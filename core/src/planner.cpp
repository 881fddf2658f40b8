// The planner contract (see planner.hpp): validation, exact re-check, length and time, once for
// every planner.

#include "rbso/core/planner.hpp"

#include "rbso/core/error.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <utility>

namespace rbso {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

PlanResult refused(PlanStatus status, const Vec2& start) {
  PlanResult result;
  result.status = status;
  result.path = {start};
  return result;
}

// Answers without a time of their own get an equal share of the batch's.
template <class Results>
void shareTime(Results& results, std::size_t count, Clock::time_point t0) {
  const double each = secondsSince(t0) / static_cast<double>(count == 0 ? 1 : count);
  for (auto& result : results) {
    if (result.planningTime == 0.0) result.planningTime = each;
  }
}

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::ExactSolution:
      return "exact_solution";
    case PlanStatus::ApproximateSolution:
      return "approximate_solution";
    case PlanStatus::Trapped:
      return "trapped";
    case PlanStatus::Timeout:
      return "timeout";
    case PlanStatus::InvalidStart:
      return "invalid_start";
    case PlanStatus::InvalidGoal:
      return "invalid_goal";
  }
  return "unknown";
}

StopCondition StopCondition::after(double seconds) {
  StopCondition stop;
  if (std::isfinite(seconds) && seconds < 1e9) {
    stop.deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
  return stop;
}

double pathLength(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

// The endpoints' verdicts, by exact (x, y, r): a lazy allocation asks for the same few hundred
// starts and goals in thousands of pairs (at 300 robots, 1.1 M disc checks for 555,000 pairs, of
// at most 600 distinct endpoints an iteration). The verdict is a function of the point and radius
// alone, the world being fixed, so remembering it changes no answer. Bounded: forgotten wholesale
// when full.
class Planner::EndpointMemo {
 public:
  template <class Check>
  bool free(const Vec2& p, double r, const Check& check) {
    const Key key{bits(p.x()), bits(p.y()), bits(r)};
    if (const auto it = verdicts_.find(key); it != verdicts_.end()) return it->second;
    if (verdicts_.size() >= kCapacity) verdicts_.clear();
    const bool verdict = check();
    verdicts_.emplace(key, verdict);
    return verdict;
  }

 private:
  static constexpr std::size_t kCapacity = 1 << 16;
  struct Key {
    std::uint64_t x, y, r;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && r == o.r; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.x * 0x9E3779B97F4A7C15ULL;
      h = (h ^ (h >> 29) ^ k.y) * 0xBF58476D1CE4E5B9ULL;
      h = (h ^ (h >> 32) ^ k.r) * 0x94D049BB133111EBULL;
      return static_cast<std::size_t>(h ^ (h >> 31));
    }
  };
  // -0.0 and 0.0 are different keys: both are asked rarely, and each gets the check's own answer.
  static std::uint64_t bits(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  std::unordered_map<Key, bool, Hash> verdicts_;
};

Planner::Planner(const CollisionChecker* checker, std::string what)
    : checker_(checker), what_(std::move(what)), endpoints_(std::make_unique<EndpointMemo>()) {
  if (!checker_) throw Error(what_ + ": the planner context has no collision checker");
}

Planner::~Planner() = default;

bool Planner::endpointFree(const Vec2& p, double r) {
  if (!finite(p)) return false;
  return endpoints_->free(p, r, [&] { return checker_->discFree(p, r); });
}

void Planner::checkRadius(double r) const {
  if (!std::isfinite(r) || !(r >= 0.0)) {
    throw GeometryError(what_ + ": robot radius must be finite and >= 0, got " + std::to_string(r));
  }
}

void Planner::certify(PlanResult& result, const Vec2& start, double r) const {
  if (result.path.empty() || result.path.front() != start) {
    throw Error(what_ + ": planner bug: a " + toString(result.status) + " path does not start at the start");
  }
  const bool check = !caps().freeByConstruction;
  for (std::size_t i = 1; check && i < result.path.size(); ++i) {
    if (!checker_->sweptDiscFree(result.path[i - 1], result.path[i], r)) {
      result.path.resize(i);
      if (result.status == PlanStatus::ExactSolution) result.status = PlanStatus::ApproximateSolution;
      break;
    }
  }
  result.length = pathLength(result.path);
}

PlanResult Planner::plan(const PlanRequest& request, const StopCondition& stop) {
  const auto t0 = Clock::now();
  checkRadius(request.robotRadius);
  const double r = request.robotRadius;
  PlanResult result;
  if (!endpointFree(request.start, r)) {
    result = refused(PlanStatus::InvalidStart, request.start);
  } else if (!endpointFree(request.goal, r)) {
    result = refused(PlanStatus::InvalidGoal, request.start);
  } else if (request.goal == request.start) {
    result = refused(PlanStatus::ExactSolution, request.start);  // already there: length 0
  } else {
    result = solve(request, stop);
    certify(result, request.start, r);
  }
  result.planningTime = secondsSince(t0);
  return result;
}

std::vector<std::vector<PlanResult>> Planner::planRows(const RowsRequest& request,
                                                       const StopCondition& stop) {
  const auto t0 = Clock::now();
  checkRadius(request.robotRadius);
  const double r = request.robotRadius;
  RowsRequest valid;
  valid.robotRadius = r;
  std::vector<std::size_t> rowOf, colOf;
  std::vector<bool> goalValid(request.goals.size());
  for (std::size_t j = 0; j < request.goals.size(); ++j) {
    goalValid[j] = endpointFree(request.goals[j], r);
    if (goalValid[j]) {
      valid.goals.push_back(request.goals[j]);
      colOf.push_back(j);
    }
  }
  std::vector<std::vector<PlanResult>> rows(request.starts.size());
  for (std::size_t i = 0; i < request.starts.size(); ++i) {
    const Vec2& start = request.starts[i];
    const bool startValid = endpointFree(start, r);
    rows[i].reserve(request.goals.size());
    for (std::size_t j = 0; j < request.goals.size(); ++j) {
      rows[i].push_back(refused(startValid ? PlanStatus::InvalidGoal : PlanStatus::InvalidStart, start));
    }
    if (startValid) {
      valid.starts.push_back(start);
      rowOf.push_back(i);
    }
  }
  if (!valid.starts.empty() && !valid.goals.empty()) {
    std::vector<std::vector<PlanResult>> solved = solveRows(valid, stop);
    if (solved.size() != valid.starts.size())
      throw Error(what_ + ": planner bug: solveRows answered the wrong rows");
    for (std::size_t a = 0; a < solved.size(); ++a) {
      if (solved[a].size() != valid.goals.size())
        throw Error(what_ + ": planner bug: a row of the wrong length");
      for (std::size_t b = 0; b < solved[a].size(); ++b) {
        PlanResult& result = rows[rowOf[a]][colOf[b]];
        result = std::move(solved[a][b]);
        certify(result, valid.starts[a], r);
      }
    }
  }
  const std::size_t count = request.starts.size() * request.goals.size();
  for (auto& row : rows) shareTime(row, count, t0);
  return rows;
}

std::vector<PlanResult> Planner::planPairs(const std::vector<PlanRequest>& requests,
                                           const StopCondition& stop) {
  const auto t0 = Clock::now();
  std::vector<PlanResult> results(requests.size());
  std::vector<PlanRequest> valid;
  std::vector<std::size_t> of;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const PlanRequest& q = requests[k];
    checkRadius(q.robotRadius);
    if (!endpointFree(q.start, q.robotRadius)) {
      results[k] = refused(PlanStatus::InvalidStart, q.start);
    } else if (!endpointFree(q.goal, q.robotRadius)) {
      results[k] = refused(PlanStatus::InvalidGoal, q.start);
    } else if (q.goal == q.start) {
      results[k] = refused(PlanStatus::ExactSolution, q.start);  // already there: length 0
    } else {
      valid.push_back(q);
      of.push_back(k);
    }
  }
  if (!valid.empty()) {
    std::vector<PlanResult> solved = solvePairs(valid, stop);
    if (solved.size() != valid.size())
      throw Error(what_ + ": planner bug: solvePairs answered the wrong count");
    for (std::size_t a = 0; a < solved.size(); ++a) {
      results[of[a]] = std::move(solved[a]);
      certify(results[of[a]], valid[a].start, valid[a].robotRadius);
    }
  }
  shareTime(results, requests.size(), t0);
  return results;
}

std::vector<double> Planner::lengthBounds(const std::vector<PlanRequest>& requests) {
  std::vector<double> bounds(requests.size(), 0.0);
  const auto finite = [](const PlanRequest& q) { return q.start.allFinite() && q.goal.allFinite(); };
  bool allFinite = true;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    if (k == 0 || requests[k].robotRadius != requests[k - 1].robotRadius)
      checkRadius(requests[k].robotRadius);
    allFinite = allFinite && finite(requests[k]);
  }
  // A request with a non-finite end keeps 0; the others are bounded, as they are when that is all
  // of them (the lazy allocator's batches: no copy).
  std::vector<PlanRequest> valid;
  std::vector<std::size_t> of;
  if (!allFinite) {
    for (std::size_t k = 0; k < requests.size(); ++k) {
      if (!finite(requests[k])) continue;
      valid.push_back(requests[k]);
      of.push_back(k);
    }
  }
  const std::vector<PlanRequest>& asked = allFinite ? requests : valid;
  if (asked.empty()) return bounds;
  const std::vector<double> solved = solveLengthBounds(asked);
  if (solved.size() != asked.size())
    throw Error(what_ + ": planner bug: solveLengthBounds answered the wrong count");
  for (std::size_t a = 0; a < solved.size(); ++a) {
    if (!(std::isfinite(solved[a]) && solved[a] >= 0.0)) {
      throw Error(what_ + ": planner bug: length bound " + std::to_string(solved[a]));
    }
    bounds[allFinite ? a : of[a]] = solved[a];
  }
  return bounds;
}

std::vector<double> Planner::solveLengthBounds(const std::vector<PlanRequest>& requests) {
  std::vector<double> bounds;
  bounds.reserve(requests.size());
  for (const PlanRequest& q : requests) bounds.push_back((q.goal - q.start).norm());
  return bounds;
}

std::vector<std::vector<PlanResult>> Planner::solveRows(const RowsRequest& request,
                                                        const StopCondition& stop) {
  std::vector<std::vector<PlanResult>> rows(request.starts.size());
  for (std::size_t i = 0; i < request.starts.size(); ++i) {
    rows[i].reserve(request.goals.size());
    for (const Vec2& goal : request.goals) {
      const auto t0 = Clock::now();
      rows[i].push_back(solve({request.starts[i], goal, request.robotRadius}, stop));
      if (rows[i].back().planningTime == 0.0) rows[i].back().planningTime = secondsSince(t0);
    }
  }
  return rows;
}

std::vector<PlanResult> Planner::solvePairs(const std::vector<PlanRequest>& requests,
                                            const StopCondition& stop) {
  std::vector<PlanResult> results;
  results.reserve(requests.size());
  for (const PlanRequest& request : requests) {
    const auto t0 = Clock::now();
    results.push_back(solve(request, stop));
    if (results.back().planningTime == 0.0) results.back().planningTime = secondsSince(t0);
  }
  return results;
}

}  // namespace rbso
