// The charts of `rbso bench`: the numbers behind them (progress series, box statistics) against
// hand-computed values, and the SVG documents' structure (well-formed, legend, bands, escaping).

#include "bench_plots.hpp"
#include "bench_data.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

namespace rbso::experiment {
namespace {

using nlohmann::json;

/// A run's record as `rbso bench` keeps it, with only the results keys the charts read.
RunRecord makeRun(const std::string& config, std::uint64_t seed, const std::vector<int>& captureSteps,
                  int steps, int targetsTotal, double pathLength, double dt = 0.1,
                  const std::string& scenario = "demo") {
  json results;
  results["captures"] = json::array();
  for (std::size_t i = 0; i < captureSteps.size(); ++i)
    results["captures"].push_back(
        {{"step", captureSteps[i]}, {"target", i}, {"robot", 0}, {"position", {0.0, 0.0}}});
  results["config"] = {{"mission", {{"dt", dt}, {"max_steps", 20000}}}};
  results["steps"] = steps;
  results["simulated_time_s"] = steps * dt;
  const int found = static_cast<int>(captureSteps.size());
  results["steps_to_all"] = found == targetsTotal ? json(captureSteps.back()) : json(nullptr);
  results["targets_found"] = found;
  results["targets_total"] = targetsTotal;
  results["path_length_total"] = pathLength;
  return {scenario, config, seed, results, ""};
}

std::vector<ConfigInfo> named(const std::vector<std::string>& names) {
  std::vector<ConfigInfo> out;
  for (const auto& n : names) out.push_back({n, {{"planner.name", n}}});
  return out;
}

/// Why `xml` is not well-formed, or "" when it is: one root element, properly nested and closed tags,
/// quoted attributes, and no '<' or stray '&' in text or attribute values.
std::string xmlProblem(const std::string& xml) {
  const std::regex entity("&(lt|gt|amp|quot|apos|#[0-9]+|#x[0-9a-fA-F]+);");
  const auto badText = [&](const std::string& text) -> std::string {
    for (std::size_t p = text.find('&'); p != std::string::npos; p = text.find('&', p + 1)) {
      const std::size_t end = text.find(';', p);
      if (end == std::string::npos || !std::regex_match(text.substr(p, end - p + 1), entity))
        return "bad entity near: " + text.substr(p, 12);
    }
    return "";
  };
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = 0;
  while (i < xml.size()) {
    if (xml[i] != '<') {
      const std::size_t next = std::min(xml.find('<', i), xml.size());
      const std::string text = xml.substr(i, next - i);
      if (open.empty() && text.find_first_not_of(" \n\r\t") != std::string::npos)
        return "text outside the root";
      if (auto problem = badText(text); !problem.empty()) return problem;
      i = next;
      continue;
    }
    if (xml.compare(i, 2, "<?") == 0 || xml.compare(i, 4, "<!--") == 0) {
      const std::string close = xml[i + 1] == '?' ? "?>" : "-->";
      const std::size_t end = xml.find(close, i);
      if (end == std::string::npos) return "unclosed " + close;
      i = end + close.size();
      continue;
    }
    if (xml.compare(i, 2, "</") == 0) {
      const std::size_t end = xml.find('>', i);
      if (end == std::string::npos) return "unclosed end tag";
      const std::string name = xml.substr(i + 2, end - i - 2);
      if (open.empty() || open.back() != name) return "unexpected </" + name + ">";
      open.pop_back();
      i = end + 1;
      continue;
    }
    std::size_t p = i + 1;
    while (p < xml.size() &&
           (std::isalnum(static_cast<unsigned char>(xml[p])) || xml[p] == '-' || xml[p] == ':'))
      ++p;
    const std::string name = xml.substr(i + 1, p - i - 1);
    if (name.empty()) return "bad tag at " + std::to_string(i);
    if (open.empty() && ++roots > 1) return "more than one root";
    while (true) {
      while (p < xml.size() && std::isspace(static_cast<unsigned char>(xml[p]))) ++p;
      if (p >= xml.size()) return "unclosed <" + name;
      if (xml.compare(p, 2, "/>") == 0) {
        i = p + 2;
        break;
      }
      if (xml[p] == '>') {
        open.push_back(name);
        i = p + 1;
        break;
      }
      const std::size_t eq = xml.find('=', p);
      if (eq == std::string::npos || eq + 1 >= xml.size() || (xml[eq + 1] != '"' && xml[eq + 1] != '\''))
        return "unquoted attribute in <" + name;
      const std::string attribute = xml.substr(p, eq - p);
      if (attribute.find_first_of(" <>/\"'") != std::string::npos) return "bad attribute in <" + name;
      const std::size_t end = xml.find(xml[eq + 1], eq + 2);
      if (end == std::string::npos) return "unclosed attribute in <" + name;
      const std::string value = xml.substr(eq + 2, end - eq - 2);
      if (value.find('<') != std::string::npos) return "'<' in an attribute of <" + name;
      if (auto problem = badText(value); !problem.empty()) return problem;
      p = end + 1;
    }
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  return roots == 1 ? "" : "no root element";
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + part.size())) ++n;
  return n;
}

/// The legend group of a chart (it holds no nested groups).
std::string legendOf(const std::string& svg) {
  const std::size_t begin = svg.find("<g class=\"legend\">");
  if (begin == std::string::npos) return "";
  return svg.substr(begin, svg.find("</g>", begin) - begin);
}

// The checker itself must catch what it is there to catch.
TEST(BenchPlots, XmlCheckerRejectsMalformedDocuments) {
  EXPECT_EQ(xmlProblem("<svg><g><text>a</text></g></svg>"), "");
  EXPECT_EQ(xmlProblem("<?xml version=\"1.0\"?>\n<svg a=\"&amp;\"/>\n"), "");
  EXPECT_NE(xmlProblem("<svg><g></svg></g>"), "");
  EXPECT_NE(xmlProblem("<svg><text>a</svg>"), "");
  EXPECT_NE(xmlProblem("<svg><text>a & b</text></svg>"), "");
  EXPECT_NE(xmlProblem("<svg><text x=\"<\">a</text></svg>"), "");
  EXPECT_NE(xmlProblem("<svg x=1/>"), "");
  EXPECT_NE(xmlProblem("<svg/><svg/>"), "");
}

// Three runs with captures at known times (dt 0.1, so step x dt is not exact), one ended early.
std::vector<RunRecord> threeRuns() {
  return {makeRun("A", 1, {10, 20, 30}, 30, 3, 100.0),   // captures at 1, 2, 3 s; ends at 3 s, all found
          makeRun("A", 2, {20, 40}, 100, 3, 200.0),      // at 2, 4 s; ends at 10 s with 2 of 3
          makeRun("A", 3, {50, 60, 80}, 100, 3, 300.0),  // at 5, 6, 8 s; ends at 10 s, all found
          makeRun("Z", 4, {10}, 1000, 3, 50.0)};         // a config not listed: ignored
}

TEST(BenchPlots, ProgressSeriesMedianAndQuartilesAtGridTimes) {
  const auto series = progressSeries(named({"A", "B"}), threeRuns(), 11);
  ASSERT_EQ(series.size(), 2u);
  const ProgressSeries& a = series[0];
  EXPECT_EQ(a.config, "A");
  EXPECT_EQ(a.runs, 3);
  ASSERT_EQ(a.time.size(), 11u);  // 0, 1, ..., 10 s: run Z's 100 s do not count
  EXPECT_DOUBLE_EQ(a.time.front(), 0.0);
  EXPECT_NEAR(a.time.back(), 10.0, 1e-9);
  EXPECT_NEAR(a.time[3], 3.0, 1e-9);
  ASSERT_EQ(a.median.size(), 11u);
  ASSERT_EQ(a.q1.size(), 11u);
  ASSERT_EQ(a.q3.size(), 11u);
  struct Expected {
    int t;
    double q1, median, q3;
  };
  // Found by t: run1 / run2 / run3, sorted, then linear-interpolation quartiles.
  const Expected expected[] = {
      {0, 0.0, 0.0, 0.0},   // 0 0 0
      {1, 0.0, 0.0, 0.5},   // 1 0 0
      {2, 0.5, 1.0, 1.5},   // 2 1 0
      {3, 0.5, 1.0, 2.0},   // 3 1 0
      {4, 1.0, 2.0, 2.5},   // 3 2 0
      {6, 2.0, 2.0, 2.5},   // 3 2 2: run 1 ended at 3 s and keeps its 3
      {8, 2.5, 3.0, 3.0},   // 3 2 3
      {10, 2.5, 3.0, 3.0},  // 3 2 3
  };
  for (const Expected& e : expected) {
    SCOPED_TRACE("t=" + std::to_string(e.t));
    EXPECT_DOUBLE_EQ(a.q1[e.t], e.q1);
    EXPECT_DOUBLE_EQ(a.median[e.t], e.median);
    EXPECT_DOUBLE_EQ(a.q3[e.t], e.q3);
  }
  // No runs: the shared grid, but no values.
  EXPECT_EQ(series[1].config, "B");
  EXPECT_EQ(series[1].runs, 0);
  EXPECT_EQ(series[1].time, a.time);
  EXPECT_TRUE(series[1].median.empty());
  EXPECT_TRUE(series[1].q1.empty());
  EXPECT_TRUE(series[1].q3.empty());
}

TEST(BenchPlots, ProgressSeriesCountsACaptureOnAGridTime) {
  // Step 3 at dt 0.1 is 0.30000000000000004 s; results keep the end rounded (0.6 s), so grid time 0.3 s
  // lies a rounding error before the capture.
  RunRecord run = makeRun("A", 1, {3}, 6, 1, 1.0);
  run.results["simulated_time_s"] = 0.6;
  const auto series = progressSeries(named({"A"}), {run}, 3);
  ASSERT_EQ(series[0].median.size(), 3u);
  EXPECT_DOUBLE_EQ(series[0].median[0], 0.0);
  EXPECT_DOUBLE_EQ(series[0].median[1], 1.0);
}

TEST(BenchPlots, ProgressSeriesWithoutRunsHasNoGrid) {
  const auto series = progressSeries(named({"A"}), {}, 101);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].runs, 0);
  EXPECT_TRUE(series[0].time.empty());
  EXPECT_EQ(progressSeries(named({"A"}), threeRuns(), 1)[0].time.size(), 2u);  // at least both ends
}

TEST(BenchPlots, BoxStatsWithTukeyWhiskersAndOutlier) {
  std::vector<RunRecord> runs;
  const double lengths[] = {3.0, 100.0, 1.0, 4.0, 2.0};
  for (int i = 0; i < 5; ++i) runs.push_back(makeRun("A", i, {10}, 10, 1, lengths[i]));
  const auto stats = boxStats(named({"A", "B"}), runs, "path_length_total");
  ASSERT_EQ(stats.size(), 2u);
  const BoxStats& a = stats[0];
  EXPECT_EQ(a.config, "A");
  EXPECT_EQ(a.count, 5);
  EXPECT_DOUBLE_EQ(a.min, 1.0);
  EXPECT_DOUBLE_EQ(a.q1, 2.0);
  EXPECT_DOUBLE_EQ(a.median, 3.0);
  EXPECT_DOUBLE_EQ(a.q3, 4.0);
  EXPECT_DOUBLE_EQ(a.max, 100.0);
  EXPECT_DOUBLE_EQ(a.whiskerLo, 1.0);  // fences at 2 - 3 = -1 and 4 + 3 = 7
  EXPECT_DOUBLE_EQ(a.whiskerHi, 4.0);
  EXPECT_EQ(a.outliers, std::vector<double>{100.0});
  EXPECT_EQ(stats[1].config, "B");
  EXPECT_EQ(stats[1].count, 0);
  EXPECT_TRUE(stats[1].outliers.empty());
}

TEST(BenchPlots, BoxStatsWhiskersNeverEnterTheBox) {
  // Quartiles 7.5 and 10, fences 3.75 and 13.75: the nearest value inside the low fence is 10,
  // above q1; the whisker stops at q1 and 0 is an outlier.
  std::vector<RunRecord> runs;
  for (double v : {0.0, 10.0, 10.0, 10.0}) runs.push_back(makeRun("A", 0, {10}, 10, 1, v));
  const BoxStats a = boxStats(named({"A"}), runs, "path_length_total")[0];
  EXPECT_DOUBLE_EQ(a.q1, 7.5);
  EXPECT_DOUBLE_EQ(a.whiskerLo, 7.5);
  EXPECT_DOUBLE_EQ(a.whiskerHi, 10.0);
  EXPECT_EQ(a.outliers, std::vector<double>{0.0});
}

TEST(BenchPlots, BoxStatsOfStepsToAllKeepOnlyRunsThatFoundAll) {
  const auto stats = boxStats(named({"A"}), threeRuns(), "steps_to_all");
  EXPECT_EQ(stats[0].count, 2);  // run 2 found 2 of 3: steps_to_all is null
  EXPECT_DOUBLE_EQ(stats[0].min, 30.0);
  EXPECT_DOUBLE_EQ(stats[0].max, 80.0);
  EXPECT_DOUBLE_EQ(stats[0].median, 55.0);
  EXPECT_EQ(boxStats(named({"A"}), threeRuns(), "no_such_key")[0].count, 0);
  EXPECT_EQ(boxStats(named({"A"}), threeRuns(), "config")[0].count, 0);  // not a number
}

class BenchPlotsSvg : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int seed = 0; seed < 3; ++seed) {
      runs.push_back(
          makeRun("prm", seed, {100 + seed, 4000, 11000 + 100 * seed}, 11753, 3, 105000.0 + 900 * seed));
      runs.push_back(makeRun(kOdd, seed, {300, 9000 + 50 * seed}, 20000, 3, 98000.0 + 500 * seed));
    }
    runs.push_back(makeRun("prm", 9, {10}, 30000, 3, 1.0, 0.1, "other"));  // another scenario
    plots = benchPlots("demo", named({"prm", kOdd, "idle"}), runs);
  }
  const std::string kOdd = "a<b&c>\"q\"";
  std::vector<RunRecord> runs;
  std::vector<PlotFile> plots;
};

TEST_F(BenchPlotsSvg, FourNamedWellFormedCharts) {
  ASSERT_EQ(plots.size(), 4u);
  EXPECT_EQ(plots[0].name, "demo-targets-over-time.svg");
  EXPECT_EQ(plots[1].name, "demo-steps-to-all.svg");
  EXPECT_EQ(plots[2].name, "demo-path-length.svg");
  EXPECT_EQ(plots[3].name, "demo-runtime-distribution.svg");
  for (const PlotFile& p : plots) {
    SCOPED_TRACE(p.name);
    EXPECT_EQ(xmlProblem(p.svg), "");
    EXPECT_NE(p.svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"720\" height=\"420\""),
              std::string::npos);
    EXPECT_NE(p.svg.find("fill=\"#ffffff\""), std::string::npos);
    EXPECT_EQ(p.svg.find("href"), std::string::npos);  // self-contained
    EXPECT_EQ(p.svg.find("<style"), std::string::npos);
  }
}

TEST_F(BenchPlotsSvg, LegendNamesEveryConfigEscaped) {
  for (const PlotFile& p : plots) {
    SCOPED_TRACE(p.name);
    const std::string legend = legendOf(p.svg);
    EXPECT_NE(legend.find(">prm ("), std::string::npos);
    EXPECT_NE(legend.find(">a&lt;b&amp;c&gt;&quot;q&quot; ("), std::string::npos);
    EXPECT_NE(legend.find(">idle (no runs)<"), std::string::npos);
    EXPECT_EQ(p.svg.find("a<b"), std::string::npos);
    EXPECT_EQ(count(legend, "<text"), 3u);
  }
  // The other scenario's run is not counted.
  EXPECT_NE(legendOf(plots[0].svg).find(">prm (n=3)<"), std::string::npos);
  EXPECT_NE(legendOf(plots[2].svg).find(">prm (n=3)<"), std::string::npos);
}

TEST_F(BenchPlotsSvg, OneBandAndMedianPerConfigWithRuns) {
  const std::string& svg = plots[0].svg;
  EXPECT_EQ(count(svg, "class=\"band\""), 2u);
  EXPECT_EQ(count(svg, "class=\"median\""), 2u);
  EXPECT_NE(svg.find("fill=\"#0072B2\""), std::string::npos);  // palette colours, by config order
  EXPECT_NE(svg.find("stroke=\"#D55E00\""), std::string::npos);
  const std::string data = svg.substr(0, svg.find("<g class=\"legend\">"));
  EXPECT_EQ(data.find("#009E73"), std::string::npos);  // "idle" draws nothing, only its legend entry
  EXPECT_NE(legendOf(svg).find("#009E73"), std::string::npos);
  // Time axis to 2000 s in steps of 500 (2000 s is the longest run), targets 0..3 in steps of 1.
  EXPECT_NE(svg.find(">simulated time (s)</text>"), std::string::npos);
  EXPECT_NE(svg.find("text-anchor=\"middle\">2000</text>"), std::string::npos);
  EXPECT_NE(svg.find("text-anchor=\"middle\">500</text>"), std::string::npos);
  EXPECT_EQ(svg.find("text-anchor=\"middle\">250</text>"), std::string::npos);
  EXPECT_NE(svg.find("text-anchor=\"end\">3</text>"), std::string::npos);
  EXPECT_EQ(svg.find("text-anchor=\"end\">0.5</text>"), std::string::npos);  // whole targets only
}

TEST_F(BenchPlotsSvg, BoxPlotsCountTheirRuns) {
  const std::string& steps = plots[1].svg;
  EXPECT_EQ(count(steps, "class=\"box\""), 1u);
  EXPECT_NE(steps.find("Only the runs that found all targets: 3 of 6"), std::string::npos);
  EXPECT_NE(legendOf(steps).find(">prm (3 of 3)<"), std::string::npos);
  EXPECT_NE(steps.find("none found all"), std::string::npos);  // kOdd's runs found 2 of 3
  EXPECT_NE(steps.find(">no runs<"), std::string::npos);
  const std::string& path = plots[2].svg;
  EXPECT_EQ(count(path, "class=\"box\""), 2u);
  // 98000..106800 (padded 5 %): labels in thousands, said in the axis title.
  EXPECT_NE(path.find(">total path length (×10³ world units)</text>"), std::string::npos);
  EXPECT_NE(path.find("text-anchor=\"end\">96</text>"), std::string::npos);  // 96..108 in steps of 2
  EXPECT_NE(path.find("text-anchor=\"end\">108</text>"), std::string::npos);
  EXPECT_EQ(path.find("text-anchor=\"end\">97.5</text>"), std::string::npos);
}

// The run-time distribution: a step up by 1 / runs at each run's steps to all; missed runs never.
TEST(BenchPlots, RuntimeDistributionStepsUpAtEachSuccess) {
  const std::vector<RunRecord> runs{
      makeRun("bug", 1, {100, 300}, 300, 2, 1.0), makeRun("bug", 2, {50, 700}, 700, 2, 1.0),
      makeRun("bug", 3, {90}, 20000, 2, 1.0), makeRun("prm", 1, {10}, 20000, 2, 1.0)};
  const auto rtd = runtimeDistributions(named({"bug", "prm", "idle"}), runs);
  ASSERT_EQ(rtd.size(), 3u);
  EXPECT_EQ(rtd[0].runs, 3);
  EXPECT_EQ(rtd[0].steps, (std::vector<double>{0, 300, 300, 700, 700}));
  EXPECT_EQ(rtd[0].fraction, (std::vector<double>{0, 0, 1.0 / 3, 1.0 / 3, 2.0 / 3}));
  EXPECT_EQ(rtd[1].fraction, (std::vector<double>{0}));  // its only run missed a target
  EXPECT_EQ(rtd[2].runs, 0);
  EXPECT_EQ(rtd[0].budget, 20000.0);
}

TEST(BenchPlots, EmptyExperimentStillDrawsCharts) {
  const auto plots = benchPlots("empty", named({"x", "y"}), {});
  ASSERT_EQ(plots.size(), 4u);
  for (const PlotFile& p : plots) {
    SCOPED_TRACE(p.name);
    EXPECT_EQ(xmlProblem(p.svg), "");
    EXPECT_EQ(count(p.svg, "class=\"band\"") + count(p.svg, "class=\"box\""), 0u);
    EXPECT_EQ(count(legendOf(p.svg), "(no runs)"), 2u);
  }
}

TEST(BenchPlots, ManyLongConfigNamesWidenThePage) {
  std::vector<std::string> names;
  for (int i = 0; i < 10; ++i) names.push_back("rrtstar-time-limit-0.05-range-" + std::to_string(i * 25));
  std::vector<RunRecord> runs;
  for (std::size_t i = 0; i < names.size(); ++i) runs.push_back(makeRun(names[i], 0, {10}, 20, 1, 1.0 * i));
  const auto plots = benchPlots("demo", named(names), runs);
  for (const PlotFile& p : plots) {
    SCOPED_TRACE(p.name);
    EXPECT_EQ(xmlProblem(p.svg), "");
    EXPECT_EQ(p.svg.find("width=\"720\""), std::string::npos);
    for (const auto& n : names) EXPECT_NE(legendOf(p.svg).find(">" + n + " ("), std::string::npos);
  }
  EXPECT_NE(plots[2].svg.find("rotate(-35"), std::string::npos);  // category labels do not fit flat
  EXPECT_EQ(plots[2].svg.find("text-anchor=\"end\">-"),
            std::string::npos);  // lengths from 0: no negative axis
  EXPECT_NE(plots[0].svg.find("stroke-dasharray=\"7 3\""), std::string::npos);  // 9th and 10th colours repeat
}

}  // namespace
}  // namespace rbso::experiment
