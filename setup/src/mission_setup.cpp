#include "rbso/setup/mission_setup.hpp"

#include "rbso/allocation/builtin_allocation.hpp"
#include "rbso/allocation/lazy_allocator.hpp"
#include "rbso/core/error.hpp"
#include "rbso/planning/builtin_planners.hpp"
#include "rbso/strategy/builtin_strategies.hpp"

#include <algorithm>
#include <mutex>
#include <optional>

namespace rbso {
namespace {

constexpr std::uint64_t kPlannerStream = 0x706c616e6e657273ULL;

}  // namespace

// Once per process: MissionSetup calls it from bench jobs and Python threads at once, and a
// component a user registered under a built-in name must not be replaced by the next mission.
void registerBuiltins() {
  static std::once_flag once;
  std::call_once(once, [] {
    registerBuiltinPlanners();
    registerBuiltinAllocation();
    registerBuiltinStrategies();
  });
}

MissionSetup::MissionSetup(Scenario scenario) : scenario_(std::move(scenario)) {
  registerBuiltins();
  collision_ = std::make_unique<CollisionWorld>(scenario_.world);

  const ComponentConfig& p = scenario_.planner;
  planner_ =
      plannerRegistry().create(p.name, {collision_.get(), p.params, mixSeed(scenario_.seed, kPlannerStream)},
                               p.nameWhere, "planner.name");

  // allocation.solver names the assigner, allocation.cost the cost model, allocation.evaluation
  // the allocator; the other allocation.* keys belong to the cost model.
  const ComponentConfig& a = scenario_.allocation;
  costName_ = "path_length";
  SourceLocation costWhere{scenario_.file, 0};
  std::optional<ParamEntry> evaluation;
  ParamEntries modelParams;
  for (const ParamEntry& e : a.params) {
    if (e.key == "cost") {
      costName_ = e.value;
      costWhere = e.where;
    } else if (e.key == "evaluation") {
      evaluation = e;
    } else {
      modelParams.push_back(e);
    }
  }
  costModel_ = costModelRegistry().create(costName_, {planner_.get(), collision_.get(), modelParams},
                                          costWhere, "allocation.cost");
  assigner_ = assignerRegistry().create(a.name, {{}}, a.nameWhere, "allocation.solver");
  // Lazy evaluation is exact only for an optimal solver: it is the default with hungarian, and
  // other solvers (greedy) evaluate the full matrix.
  const bool optimalSolver = a.name == "hungarian";
  evaluation_ = optimalSolver ? "lazy" : "full";
  if (evaluation) {
    if (evaluation->value != "lazy" && evaluation->value != "full") {
      throw ConfigError(evaluation->where, "allocation.evaluation",
                        "'" + evaluation->value + "' is not one of lazy, full");
    }
    if (evaluation->value == "lazy" && !optimalSolver) {
      throw ConfigError(evaluation->where, "allocation.evaluation",
                        "lazy needs the optimal solver (hungarian); solver '" + a.name + "' takes full");
    }
    evaluation_ = evaluation->value;
  }
  if (evaluation_ == "lazy") {
    allocator_ = std::make_unique<LazyAllocator>(*costModel_);
  } else {
    allocator_ = std::make_unique<FullAllocator>(*costModel_, *assigner_);
  }

  const ComponentConfig& s = scenario_.strategy;
  const StrategyContext context{
      collision_.get(), scenario_.swarm.radius, s.params,
      scenario_.swarm.speed * scenario_.mission.dt * scenario_.mission.maxStepsPerIteration,
      scenario_.signal.captureDistance};
  strategy_ = strategyRegistry().create(s.name, context, s.nameWhere, "strategy.name");
}

MissionSetup::~MissionSetup() = default;

RunRecord MissionSetup::run(const MissionOptions& options) {
  MissionComponents components{strategy_.get(), costModel_.get(), assigner_.get(),
                               planner_.get(),  collision_.get(), allocator_.get()};
  return runMission(scenario_, components, options);
}

Settings MissionSetup::resolvedConfig() const {
  Settings out;
  for (const auto& kv : resolvedSettings(scenario_)) {
    const bool componentEntry = kv.first.rfind("strategy.", 0) == 0 || kv.first.rfind("planner.", 0) == 0;
    if (!componentEntry || kv.first == "strategy.name" || kv.first == "planner.name") out.push_back(kv);
    if (kv.first == "strategy.name") {
      for (const ParamInfo& info : strategy_->params()) out.emplace_back("strategy." + info.key, info.value);
    }
    if (kv.first == "planner.name") {
      for (const ParamInfo& info : planner_->params()) out.emplace_back("planner." + info.key, info.value);
    }
  }
  // The cost model as chosen (default included).
  auto cost =
      std::find_if(out.begin(), out.end(), [](const auto& kv) { return kv.first == "allocation.cost"; });
  if (cost == out.end()) out.emplace_back("allocation.cost", costName_);
  auto evaluation = std::find_if(out.begin(), out.end(),
                                 [](const auto& kv) { return kv.first == "allocation.evaluation"; });
  if (evaluation == out.end()) out.emplace_back("allocation.evaluation", evaluation_);
  return out;
}

}  // namespace rbso
