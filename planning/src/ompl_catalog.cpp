// The catalog of OMPL 1.5 geometric planners: names, summaries, row strategies and factories. The only
// translation unit that includes the planner headers.
//
// Not offered: VFRRT (needs a user vector field over the space, which a path-length problem does not
// have), and the experience frameworks Thunder and Lightning (their ThunderRetrieveRepair and
// LightningRetrieveRepair planners repair paths from an experience database and do not plan alone), and
// LazyLBTRRT: OMPL 1.5.2 aborts the process in it (assertion `v != source_->getId()` in
// LPAstarOnGraph::removeEdge when an edge at the start turns out invalid; Debian's libompl keeps
// assertions), e.g. on the easy map of tests/planning/ompl_planner_test.cpp.

#include "ompl_catalog.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/AnytimePathShortening.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/quotientspace/QRRT.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/TSRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <memory>

namespace rbso::ompl_detail {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

double* coords(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* coords(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

const ob::RealVectorBounds& boundsOf(const ob::SpaceInformationPtr& si) {
  return si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
}

// LazyPRM(*) grow their roadmap only inside solve(); this exposes the growth (uniform samples, not
// checked: LazyPRM checks vertices and edges only on candidate paths) as PRM::growRoadmap does.
template <class Base>
class GrowableLazyPrm : public Base {
 public:
  using Base::Base;
  void grow(const ob::PlannerTerminationCondition& ptc) {
    if (!this->isSetup()) this->setup();
    if (!this->sampler_) this->sampler_ = this->si_->allocStateSampler();
    while (!ptc) {
      ob::State* state = this->si_->allocState();
      this->sampler_->sampleUniform(state);
      this->addMilestone(state);  // the roadmap owns the state
    }
  }
};

// TSRRT's task space for a point robot: the plane itself (identity projection and lift).
class PlaneTaskSpace : public og::TaskSpaceConfig {
 public:
  explicit PlaneTaskSpace(const ob::RealVectorBounds& bounds) : bounds_(bounds) {}
  int getDimension() const override { return 2; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> ts) const override {
    ts(0) = coords(state)[0];
    ts(1) = coords(state)[1];
  }
  void sample(Eigen::Ref<Eigen::VectorXd> ts) const override {
    for (int i = 0; i < 2; ++i) ts(i) = rng_.uniformReal(bounds_.low[i], bounds_.high[i]);
  }
  bool lift(const Eigen::Ref<Eigen::VectorXd>& ts, const ob::State* /*seed*/,
            ob::State* state) const override {
    coords(state)[0] = ts(0);
    coords(state)[1] = ts(1);
    return true;
  }

 private:
  ob::RealVectorBounds bounds_;
  mutable ompl::RNG rng_;  // created under the seeding lock
};

// OMPL 1.5.2's LBT-RRT never initialises the start motion's lower-bound cost (LBTRRT.h: `double
// costLb_;`, set for every other motion from its parent's), so its children's costs start from
// whatever the heap held and two runs with the same seed differ. One solve that stops at once
// adds the start; it then gets its true cost, 0, and the real solve goes on from there.
class InitialisedLbtRrt : public og::LBTRRT {
 public:
  using LBTRRT::LBTRRT;
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    if (idToMotionMap_.empty()) {
      LBTRRT::solve(ob::PlannerTerminationCondition([] { return true; }));
      for (Motion* start : idToMotionMap_) start->costLb_ = 0.0;
    }
    return LBTRRT::solve(ptc);
  }
};

template <class P>
PlannerSpec::MakeFn plain() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

PlannerSpec single(const char* name, RowKind kind, bool treeCapable, bool optimizing, const char* summary,
                   PlannerSpec::MakeFn make, bool multiThreaded = false) {
  PlannerSpec s;
  s.name = name;
  s.summary = summary;
  s.kind = kind;
  s.treeCapable = treeCapable;
  s.optimizing = optimizing;
  s.multiThreaded = multiThreaded;
  s.make = std::move(make);
  return s;
}

template <class P>
PlannerSpec prmLike(const char* name, bool optimizing, const char* summary) {
  PlannerSpec s = single(name, RowKind::Roadmap, false, optimizing, summary, plain<P>());
  s.grow = [](ob::Planner& p, const ob::PlannerTerminationCondition& ptc) {
    static_cast<P&>(p).growRoadmap(ptc);
  };
  s.milestones = [](const ob::Planner& p) { return std::size_t(static_cast<const P&>(p).milestoneCount()); };
  return s;
}

template <class P>
PlannerSpec lazyPrmLike(const char* name, bool optimizing, const char* summary) {
  using G = GrowableLazyPrm<P>;
  PlannerSpec s = single(name, RowKind::Roadmap, false, optimizing, summary, plain<G>());
  s.lazyEdges = true;
  s.grow = [](ob::Planner& p, const ob::PlannerTerminationCondition& ptc) { static_cast<G&>(p).grow(ptc); };
  s.milestones = [](const ob::Planner& p) { return std::size_t(static_cast<const G&>(p).milestoneCount()); };
  return s;
}

template <class P>
PlannerSpec sparsLike(const char* name, const char* summary) {
  PlannerSpec s = single(name, RowKind::Roadmap, false, true, summary, plain<P>());
  s.grow = [](ob::Planner& p, const ob::PlannerTerminationCondition& ptc) {
    static_cast<P&>(p).constructRoadmap(ptc, true);  // also stops at max_failures
  };
  s.milestones = [](const ob::Planner& p) { return std::size_t(static_cast<const P&>(p).milestoneCount()); };
  return s;
}

std::vector<PlannerSpec> buildCatalog() {
  constexpr RowKind kTree = RowKind::Tree;
  constexpr RowKind kPairs = RowKind::Pairs;
  // 500 RRT* iterations on the paper map take ~12 ms and reach every goal of a 20-goal row at ~1.016 x
  // the geodesic optimum (bench/ompl_bench.cpp: rrtstar against rrtstar_time_only).
  constexpr int kAnytimeIterations = 500;
  std::vector<PlannerSpec> c;
  // ---- multi-query roadmaps ----
  c.push_back(prmLike<og::PRM>(
      "prm", false, "PRM (Kavraki et al. 1996), k = 10 neighbours; roadmap kept, one Dijkstra per row"));
  c.push_back(prmLike<og::PRMstar>(
      "prmstar", true,
      "PRM* (Karaman & Frazzoli 2011), k(n) neighbours; roadmap kept, one Dijkstra per row"));
  c.push_back(lazyPrmLike<og::LazyPRM>(
      "lazyprm", false, "Lazy PRM (Bohlin & Kavraki 2000); roadmap kept, lazily checked Dijkstra per row"));
  c.push_back(lazyPrmLike<og::LazyPRMstar>(
      "lazyprmstar", true,
      "Lazy PRM* (Karaman & Frazzoli 2011); roadmap kept, lazily checked Dijkstra per row"));
  c.push_back(sparsLike<og::SPARS>(
      "spars", "SPARS sparse roadmap spanner (Dobson, Krontiris & Bekris 2012); kept, one Dijkstra per row"));
  c.push_back(sparsLike<og::SPARStwo>(
      "spars2", "SPARS2 sparse roadmap spanner (Dobson & Bekris 2013); kept, one Dijkstra per row"));
  // ---- asymptotically (near-)optimal trees: one tree per row ----
  c.push_back(single("rrtstar", kTree, true, true, "RRT* (Karaman & Frazzoli 2011); one tree per row",
                     plain<og::RRTstar>()));
  c.back().defaultIterations = kAnytimeIterations;
  c.push_back(single("informedrrtstar", kTree, true, true,
                     "Informed RRT* (Gammell, Srinivasa & Barfoot 2014); one tree per row",
                     plain<og::InformedRRTstar>()));
  c.back().defaultIterations = kAnytimeIterations;
  c.push_back(single("sorrtstar", kTree, true, true,
                     "Sorted Informed RRT* (Gammell et al. 2018); one tree per row", plain<og::SORRTstar>()));
  c.back().defaultIterations = kAnytimeIterations;
  c.push_back(single("rrtsharp", kTree, true, true, "RRT# (Arslan & Tsiotras 2013); one tree per row",
                     plain<og::RRTsharp>()));
  c.back().defaultIterations = kAnytimeIterations;
  c.push_back(single("rrtxstatic", kTree, true, true,
                     "RRTX, static version (Otte & Frazzoli 2015); one tree per row",
                     plain<og::RRTXstatic>()));
  c.back().defaultIterations = kAnytimeIterations;
  c.push_back(single("lbtrrt", kTree, true, true,
                     "LBT-RRT, near-optimal (Salzman & Halperin 2014); one tree per row",
                     plain<InitialisedLbtRrt>()));
  c.back().defaultIterations = kAnytimeIterations;
  c.push_back(single("sst", kTree, true, true,
                     "SST, near-optimal sparse tree (Li, Littlefield & Bekris 2016); one tree per row",
                     plain<og::SST>()));
  c.back().defaultIterations = kAnytimeIterations;
  c.push_back(
      single("fmt", kTree, true, true, "FMT* (Janson et al. 2015); one tree per row", plain<og::FMT>()));
  // ---- feasibility trees: pairs by default, one tree per row on request ----
  c.push_back(single("rrt", kPairs, true, false, "RRT (LaValle & Kuffner 2001); pairs in parallel",
                     plain<og::RRT>()));
  c.push_back(single("lazyrrt", kPairs, true, false,
                     "Lazy RRT (Bohlin & Kavraki 2000 style); pairs in parallel", plain<og::LazyRRT>()));
  c.back().lazyEdges = true;
  c.push_back(single("trrt", kPairs, true, false, "T-RRT (Jaillet, Cortes & Simeon 2010); pairs in parallel",
                     plain<og::TRRT>()));
  c.push_back(single("est", kPairs, true, false, "EST (Hsu, Latombe & Motwani 1997); pairs in parallel",
                     plain<og::EST>()));
  c.push_back(single("projest", kPairs, true, false, "EST on a grid projection (OMPL); pairs in parallel",
                     plain<og::ProjEST>()));
  c.push_back(single("kpiece1", kPairs, true, false, "KPIECE (Sucan & Kavraki 2009); pairs in parallel",
                     plain<og::KPIECE1>()));
  c.push_back(single("stride", kPairs, true, false, "STRIDE (Gipson, Moll & Kavraki 2013); pairs in parallel",
                     plain<og::STRIDE>()));
  c.push_back(single("pdst", kPairs, true, false, "PDST (Ladd & Kavraki 2004); pairs in parallel",
                     plain<og::PDST>()));
  c.push_back(single("rlrt", kPairs, true, false,
                     "RLRT, range-limited random tree (Kleinbort et al. 2016); pairs", plain<og::RLRT>()));
  c.push_back(
      single("prrt", kPairs, true, false, "Parallel RRT (OMPL, 2 threads); pairs", plain<og::pRRT>(), true));
  // ---- bidirectional or goal-directed: pairs ----
  c.push_back(single("rrtconnect", kPairs, false, false,
                     "RRT-Connect (Kuffner & LaValle 2000); pairs in parallel", plain<og::RRTConnect>()));
  c.push_back(single("bitrrt", kPairs, false, false,
                     "Bidirectional T-RRT (Devaurs et al. 2013); pairs in parallel", plain<og::BiTRRT>()));
  c.push_back(single("biest", kPairs, false, false, "Bidirectional EST (Hsu et al. 1997); pairs in parallel",
                     plain<og::BiEST>()));
  c.push_back(single("sbl", kPairs, false, false, "SBL (Sanchez & Latombe 2003); pairs in parallel",
                     plain<og::SBL>()));
  c.push_back(
      single("psbl", kPairs, false, false, "Parallel SBL (OMPL, 2 threads); pairs", plain<og::pSBL>(), true));
  c.push_back(single("bkpiece1", kPairs, false, false, "Bidirectional KPIECE (Sucan & Kavraki 2009); pairs",
                     plain<og::BKPIECE1>()));
  c.push_back(single("lbkpiece1", kPairs, false, false,
                     "Lazy bidirectional KPIECE (Sucan & Kavraki 2009); pairs", plain<og::LBKPIECE1>()));
  c.push_back(single("birlrt", kPairs, false, false, "Bidirectional RLRT (Kleinbort et al. 2016); pairs",
                     plain<og::BiRLRT>()));
  c.push_back(single("bfmt", kPairs, false, true,
                     "Bidirectional FMT* (Starek et al. 2015); pairs in parallel", plain<og::BFMT>()));
  c.push_back(single("bitstar", kPairs, false, true,
                     "BIT* (Gammell, Srinivasa & Barfoot 2015); anytime, full time_limit per pair",
                     plain<og::BITstar>()));
  c.push_back(single("abitstar", kPairs, false, true,
                     "ABIT* (Strub & Gammell 2020); anytime, full time_limit per pair",
                     plain<og::ABITstar>()));
  c.push_back(single("aitstar", kPairs, false, true,
                     "AIT* (Strub & Gammell 2020); anytime, full time_limit per pair", plain<og::AITstar>()));
  c.push_back(single("cforest", kPairs, false, true,
                     "CForest, parallel RRT* trees (Otte & Correll 2013); anytime, full time_limit per pair",
                     plain<og::CForest>(), true));
  c.push_back(
      single("aps", kPairs, false, true,
             "Anytime Path Shortening (Luo & Hauser 2014), parallel planners; full time_limit per pair",
             plain<og::AnytimePathShortening>(), true));
  c.push_back(single("qrrt", kPairs, false, false,
                     "Quotient-space RRT (Orthey & Toussaint 2019), one level (the plane); pairs",
                     [](const ob::SpaceInformationPtr& si) {
                       std::vector<ob::SpaceInformationPtr> levels{si};
                       return std::make_shared<og::QRRT>(levels);
                     }));
  c.push_back(single("tsrrt", kPairs, false, false,
                     "Task-space RRT (Shkolnik & Tedrake 2009), task space = the plane; pairs",
                     [](const ob::SpaceInformationPtr& si) {
                       return std::make_shared<og::TSRRT>(si, std::make_shared<PlaneTaskSpace>(boundsOf(si)));
                     }));
  // XXL is not registered: on the paper map it throws "Region out of bounds" from OMPL 1.5.2's
  // decomposition during a mission (seen in RunCli.EveryRegisteredPlannerRunsAMission).

  std::sort(c.begin(), c.end(), [](const PlannerSpec& a, const PlannerSpec& b) { return a.name < b.name; });
  return c;
}

}  // namespace

const std::vector<PlannerSpec>& catalog() {
  static const std::vector<PlannerSpec> specs = buildCatalog();
  return specs;
}

const PlannerSpec* findSpec(const std::string& name) {
  for (const PlannerSpec& s : catalog()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace rbso::ompl_detail
