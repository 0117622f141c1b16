#include "dtec/replay/replay_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "dtec/replay/priority.hpp"

namespace dtec::replay {
namespace {

TEST(ReplayConfig, DefaultsAreThePapers) {
  const ReplayConfig c;
  EXPECT_EQ(c.capacity, 10000u);
  EXPECT_EQ(c.priority_exponent, 0.9);
  EXPECT_EQ(c.importance_exponent, 0.8);
  EXPECT_EQ(c.priority_epsilon, 1e-3);
  EXPECT_EQ(c.freshness_epsilon, 1e-3);
  EXPECT_EQ(c.mu, 0.95);
  EXPECT_EQ(c.importance_anneal_steps, 0u);
  EXPECT_TRUE(c.stratified);
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.importance_exponent_at(1000000), 0.8);  // no annealing: constant β2
}

struct BadField {
  const char* field;
  std::function<void(ReplayConfig&)> spoil;
};

TEST(ReplayConfig, ValidateNamesTheBadField) {
  const BadField cases[] = {
      {"capacity", [](ReplayConfig& c) { c.capacity = 0; }},
      {"capacity", [](ReplayConfig& c) { c.capacity = std::size_t{1} << 33; }},
      {"kind", [](ReplayConfig& c) { c.kind = static_cast<ReplayKind>(7); }},
      {"priority_exponent", [](ReplayConfig& c) { c.priority_exponent = -0.1; }},
      {"priority_exponent", [](ReplayConfig& c) { c.priority_exponent = 1.5; }},
      {"priority_exponent", [](ReplayConfig& c) { c.priority_exponent = std::nan(""); }},
      {"importance_exponent", [](ReplayConfig& c) { c.importance_exponent = 1.01; }},
      {"importance_exponent_final", [](ReplayConfig& c) { c.importance_exponent_final = -1; }},
      {"priority_epsilon", [](ReplayConfig& c) { c.priority_epsilon = 0; }},
      {"priority_epsilon", [](ReplayConfig& c) { c.priority_epsilon = INFINITY; }},
      {"freshness_epsilon", [](ReplayConfig& c) { c.freshness_epsilon = -1e-3; }},
      {"mu", [](ReplayConfig& c) { c.mu = 0; }},
      {"mu", [](ReplayConfig& c) { c.mu = 1.0001; }},
  };
  for (const auto& bad : cases) {
    ReplayConfig c;
    bad.spoil(c);
    try {
      c.validate();
      ADD_FAILURE() << "accepted a bad " << bad.field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("ReplayConfig.") + bad.field + " ="),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(ReplayConfig, Beta2AnnealingIsLinearAndCapped) {
  // mlpack annealed β without a cap, so β grew past 1.
  ReplayConfig c;
  c.importance_exponent = 0.4;
  c.importance_exponent_final = 1.0;
  c.importance_anneal_steps = 10;
  EXPECT_DOUBLE_EQ(c.importance_exponent_at(0), 0.4);
  EXPECT_DOUBLE_EQ(c.importance_exponent_at(5), 0.7);
  EXPECT_DOUBLE_EQ(c.importance_exponent_at(10), 1.0);
  EXPECT_EQ(c.importance_exponent_at(11), 1.0);
  EXPECT_EQ(c.importance_exponent_at(1000000000), 1.0);
  // Annealing downwards is capped too.
  c.importance_exponent = 0.8;
  c.importance_exponent_final = 0.2;
  EXPECT_DOUBLE_EQ(c.importance_exponent_at(5), 0.5);
  EXPECT_EQ(c.importance_exponent_at(100), 0.2);
}

TEST(ReplayKind, Names) {
  EXPECT_EQ(to_string(ReplayKind::kUniform), "uniform");
  EXPECT_EQ(to_string(ReplayKind::kPrioritized), "per");
  EXPECT_EQ(to_string(ReplayKind::kFreshness), "fper");
}

TEST(Priority, EquationsByHand) {
  // Eq. priority: |δ| + ε2.
  EXPECT_DOUBLE_EQ(per_priority(-2.5, 1e-3), 2.501);
  EXPECT_DOUBLE_EQ(per_priority(0.0, 1e-3), 1e-3);
  // Eq. freshnessPER: μ^n |δ| + ε3 = 0.95² · 2 + 0.001 = 1.806.
  EXPECT_DOUBLE_EQ(freshness_priority(-2.0, 2, 0.95, 1e-3), 1.806);
  EXPECT_DOUBLE_EQ(freshness_priority(2.0, 0, 0.95, 1e-3), 2.001);
  // p^β1 is a power, not a product (mlpack multiplied by α): 4^0.5 = 2.
  EXPECT_DOUBLE_EQ(sampling_weight(4.0, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(sampling_weight(7.3, 0.0), 1.0);
  // Eq. ISweight: (M·P)^−β2 = (10 · 0.4)^−0.5 = 0.5.
  EXPECT_DOUBLE_EQ(importance_weight(0.4, 10, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(importance_weight(0.4, 10, 0.0), 1.0);
}

}  // namespace
}  // namespace dtec::replay
