// The figures drawn from small synthetic aggregates: every output exists,
// the PDFs are PDFs, and the scripts ask for IEEE sizes and 8/9-pt text.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/run_command.hpp"
#include "../support/temp_dir.hpp"
#include "dtec/reproduce/plan.hpp"
#include "dtec/reproduce/plots.hpp"
#include "dtec/reproduce/profile.hpp"
#include "dtec/util/error.hpp"

namespace dtec::reproduce {
namespace {

namespace fs = std::filesystem;

MeanCi m(double mean, double ci) { return {mean, ci, 3, {}}; }

Tail tail(double scale) {
  Tail t;
  t.reward = m(50 * scale, 2);
  t.latency_ms = m(100 * scale, 5);
  t.delivered_latency_ms = m(90 * scale, 4);
  t.p95_latency_ms = m(140 * scale, 6);
  t.delivery_rate = m(0.95, 0.01);
  t.qoe = m(12 * scale, 0.5);
  t.hfqoe = m(0.98, 0.005);
  t.greedy_reward = m(50 * scale, 2);
  return t;
}

/// Five algorithms over 40 rounds, a replay sweep (Fig. 6), two reward
/// sweeps (Fig. 7) and the users sweep (Fig. 8), latencies over a decade.
Aggregates synthetic() {
  Aggregates a;
  a.curve_rounds = 40;
  a.curve_tail_rounds = 10;
  a.sweep_tail_rounds = 10;
  a.curve_algorithms = {"fper-cddpg", "dt-opt", "avg2k", "causal", "oracle"};
  for (std::size_t i = 0; i < a.curve_algorithms.size(); ++i) {
    std::vector<MeanCi> c;
    for (int t = 0; t < a.curve_rounds; ++t) c.push_back(m(50 + i + (t % 3), 1.5));
    a.fig4.push_back(c);
    a.fig5.push_back(tail(1 + 0.05 * i));
  }
  SweepResult mu{SweepParameter::kMu, {0.9, 0.99}, {"fper-cddpg"}, {{tail(1), tail(1.1)}}, {}, {}};
  mu.curves = {a.fig4[0], a.fig4[1]};
  SweepResult deadline{SweepParameter::kDeadline,
                       {0.12, 0.15},
                       {"fper-cddpg", "avg2k"},
                       {{tail(1), tail(1)}, {tail(0.9), tail(1)}},
                       {},
                       {}};
  SweepResult hfqoe{SweepParameter::kHfqoeThreshold,
                    {0.95, 0.99},
                    {"fper-cddpg", "avg2k"},
                    {{tail(1), tail(1)}, {tail(0.9), tail(1)}},
                    {},
                    {}};
  SweepResult users{SweepParameter::kUsers, {2, 4, 8, 16}, {"fper-cddpg", "avg2k"}, {}, {}, {}};
  for (double s : {1.0, 1.4})
    users.tail.push_back({tail(0.5 * s), tail(1 * s), tail(2 * s), tail(4 * s)});
  a.sweeps = {mu, deadline, hfqoe, users};
  return a;
}

class ReproducePlots : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* f : {"fig4", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10"}) {
      fs::create_directories(dir_ / f);
    }
  }
  Plan plan_ =
      build_plan(registry::builtin(),
                 load_profile(registry::builtin(),
                              std::string(DTEC_SOURCE_DIR) + "/tests/data/reproduce/tiny.toml"));
  test::TempDir dir_{"dtec-plots"};
};

TEST_F(ReproducePlots, EveryFigureHasColumnAndPagePdfsAtIeeeSizes) {
  draw_figures(synthetic(), plan_, dir_.path());
  for (const char* f : {"fig4", "fig5", "fig6", "fig7", "fig8"}) {
    const fs::path d = dir_ / f;
    for (const std::string out : {"-column.pdf", "-page.pdf"}) {
      EXPECT_EQ(test::slurp(d / (f + out)).substr(0, 4), "%PDF") << f << out;
    }
    EXPECT_GT(fs::file_size(d / (std::string(f) + ".png")), 1000u) << f;
    EXPECT_GT(fs::file_size(d / (std::string(f) + ".svg")), 1000u) << f;
    const std::string gp = test::slurp(d / (std::string(f) + ".gp"));
    EXPECT_NE(gp.find("set terminal pdfcairo size 3.5in,"), std::string::npos) << f;
    EXPECT_NE(gp.find("set terminal pdfcairo size 7.16in,"), std::string::npos) << f;
    // Cairo draws N pt at 4/3 N on a PDF page: 8 pt needs fontscale 0.75.
    EXPECT_NE(gp.find("font 'DejaVu Sans,8' fontscale 0.75"), std::string::npos) << f;
    EXPECT_NE(gp.find("set tics scale 0.5 font ',8'"), std::string::npos) << f;
    EXPECT_NE(gp.find("set title font ',9'"), std::string::npos) << f;
    EXPECT_EQ(gp.find(" opaque"), std::string::npos) << f << ": a key box over the data";
  }
  EXPECT_FALSE(fs::exists(dir_ / "fig9" / "fig9.gp"));  // no f_max sweep
  // Fig. 7's panels are titled by what they sweep.
  const std::string fig7 = test::slurp(dir_ / "fig7" / "fig7.gp");
  EXPECT_NE(fig7.find("set title '(a) deadline T_{th}'"), std::string::npos);
  EXPECT_NE(fig7.find("set title '(b) fairness hfQoE_{th}'"), std::string::npos);
  // Every latency panel of the sweeps is on a log axis, nothing else is;
  // each says which (user, slot) pairs it covers.
  const std::string fig8 = test::slurp(dir_ / "fig8" / "fig8.gp");
  for (const char* title : {"(a) latency: finite T_k", "(b) delivered FoVs only",
                            "(c) p95: all (user, slot)"}) {
    const std::size_t at = fig8.find(std::string("set title '") + title + "'");
    ASSERT_NE(at, std::string::npos) << title;
    EXPECT_NE(fig8.substr(at, 400).find("\nset logscale y"), std::string::npos) << title;
  }
  // Fig. 8's fairness panels, after the six resource panels, on linear axes.
  for (const char* title : {"(g) fairness of deliveries", "(h) starved users"}) {
    const std::size_t at = fig8.find(std::string("set title '") + title + "'");
    ASSERT_NE(at, std::string::npos) << title;
    EXPECT_NE(fig8.substr(at, 400).find("\nunset logscale y"), std::string::npos) << title;
  }
  EXPECT_NE(fig8.find("set ylabel 'Jain''s index'"), std::string::npos);  // the quote doubled
  // Fig. 5's three latency panels say which latency each shows.
  const std::string fig5 = test::slurp(dir_ / "fig5" / "fig5.gp");
  for (const char* title : {"(a) latency (ms)", "(b) delivered (ms)", "(c) p95 (ms)"}) {
    EXPECT_NE(fig5.find(std::string("set title '") + title + "'"), std::string::npos) << title;
  }
  const std::size_t rate = fig8.find("set title '(d) delivery rate'");
  ASSERT_NE(rate, std::string::npos);
  EXPECT_NE(fig8.substr(rate, 400).find("unset logscale y"), std::string::npos);
  EXPECT_EQ(fig7.find("\nset logscale y"), std::string::npos);
}

TEST_F(ReproducePlots, MissingGnuplotIsAnInputError) {
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (dir_ / "nothing-here").c_str(), 1);
  EXPECT_THROW(draw_figures(synthetic(), plan_, dir_.path()), InputError);
  ::setenv("PATH", path.c_str(), 1);
}

}  // namespace
}  // namespace dtec::reproduce
