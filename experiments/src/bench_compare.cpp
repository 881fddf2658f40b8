#include "bench_compare.hpp"

#include "bench_stats.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace rbso::experiment {
namespace {

constexpr int kBootstrapResamples = 10000;
constexpr std::uint64_t kBootstrapSeed = 1;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string cell(double v) { return std::isnan(v) ? "" : shortestText(v); }

}  // namespace

const std::vector<std::string>& comparedMetrics() {
  static const std::vector<std::string> kMetrics{"steps_to_all", "targets_found", "path_length",
                                                 "planning_time"};
  return kMetrics;
}

double metricOf(const RunRecord& run, const std::string& metric) {
  const nlohmann::json& r = run.results;
  if (metric == "steps_to_all") {
    return r.at("steps_to_all").is_null() ? r.at("config").at("mission").at("max_steps").get<double>()
                                          : r.at("steps_to_all").get<double>();
  }
  if (metric == "targets_found") return r.at("targets_found").get<double>();
  if (metric == "path_length") return r.at("path_length_total").get<double>();
  return r.at("planning").at("time_s").get<double>();
}

std::vector<Comparison> compareConfigs(const std::vector<RunRecord>& runs, const nlohmann::json& manifest) {
  std::vector<std::string> configs;
  for (const auto& c : manifest.at("configs")) configs.push_back(c.at("name").get<std::string>());
  std::vector<Comparison> out;
  for (const auto& s : manifest.at("scenarios")) {
    const std::string scenario = s.at("label").get<std::string>();
    // config -> seed -> run, finished runs only
    std::map<std::string, std::map<std::uint64_t, const RunRecord*>> bySeed;
    for (const RunRecord& r : runs) {
      if (r.scenario == scenario && !r.failed()) bySeed[r.config][r.seed] = &r;
    }
    for (const std::string& metric : comparedMetrics()) {
      const std::size_t first = out.size();
      for (std::size_t a = 0; a < configs.size(); ++a) {
        for (std::size_t b = a + 1; b < configs.size(); ++b) {
          Comparison c{scenario, metric, configs[a], configs[b], 0, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
          std::vector<double> diffs, all_a, all_b;
          for (const auto& [seed, run] : bySeed[configs[a]]) {
            all_a.push_back(metricOf(*run, metric));
            const auto other = bySeed[configs[b]].find(seed);
            if (other != bySeed[configs[b]].end())
              diffs.push_back(metricOf(*run, metric) - metricOf(*other->second, metric));
          }
          for (const auto& [seed, run] : bySeed[configs[b]]) all_b.push_back(metricOf(*run, metric));
          c.n = static_cast<int>(diffs.size());
          if (!diffs.empty()) {
            const MedianInterval m = bootstrapMedian(diffs, kBootstrapResamples, kBootstrapSeed);
            c.medianDiff = m.median;
            c.ciLow = m.low;
            c.ciHigh = m.high;
            c.wilcoxonP = wilcoxonTwoSided(diffs);
          }
          if (!all_a.empty() && !all_b.empty()) c.a12 = varghaDelaneyA12(all_a, all_b);
          out.push_back(std::move(c));
        }
      }
      // Holm across the pairs of this scenario and metric (pairs without a p-value left out).
      std::vector<double> p;
      std::vector<std::size_t> at;
      for (std::size_t k = first; k < out.size(); ++k) {
        if (!std::isnan(out[k].wilcoxonP)) {
          p.push_back(out[k].wilcoxonP);
          at.push_back(k);
        }
      }
      const std::vector<double> adjusted = holmAdjusted(p);
      for (std::size_t k = 0; k < at.size(); ++k) out[at[k]].pHolm = adjusted[k];
    }
  }
  return out;
}

std::string comparisonsCsv(const std::vector<Comparison>& rows) {
  std::ostringstream o;
  o << "scenario,metric,config_a,config_b,n,median_diff,ci_low,ci_high,wilcoxon_p,p_holm,a12\n";
  for (const Comparison& c : rows) {
    o << c.scenario << ',' << c.metric << ',' << c.configA << ',' << c.configB << ',' << c.n << ','
      << cell(c.medianDiff) << ',' << cell(c.ciLow) << ',' << cell(c.ciHigh) << ',' << cell(c.wilcoxonP)
      << ',' << cell(c.pHolm) << ',' << cell(c.a12) << '\n';
  }
  return o.str();
}

}  // namespace rbso::experiment
