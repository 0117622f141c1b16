#include "dtec/nn/polyak.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "dtec/nn/finite.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {
namespace {

struct Pair {
  Mlp target;
  Mlp source;
};

Pair make_pair_of_nets() {
  Rng a(1), b(2);
  return {Mlp({6, 5, 3}, Activation::kTanh, a, MlpInit{std::nullopt}),
          Mlp({6, 5, 3}, Activation::kTanh, b, MlpInit{std::nullopt})};
}

TEST(Polyak, TauOneCopies) {
  Pair p = make_pair_of_nets();
  polyak_update(p.target, p.source, 1.0);
  for (std::size_t l = 0; l < p.target.num_layers(); ++l) {
    EXPECT_EQ(p.target.layers()[l].weight, p.source.layers()[l].weight);
    EXPECT_EQ(p.target.layers()[l].bias, p.source.layers()[l].bias);
  }
}

TEST(Polyak, TauZeroLeavesTarget) {
  Pair p = make_pair_of_nets();
  const Mlp before = p.target;
  polyak_update(p.target, p.source, 0.0);
  for (std::size_t l = 0; l < p.target.num_layers(); ++l) {
    EXPECT_EQ(p.target.layers()[l].weight, before.layers()[l].weight);
    EXPECT_EQ(p.target.layers()[l].bias, before.layers()[l].bias);
  }
}

TEST(Polyak, PaperTauEqualsFormula) {
  // ς = 0.01: θ' ← 0.01·θ + 0.99·θ', entry by entry.
  Pair p = make_pair_of_nets();
  const Mlp before = p.target;
  polyak_update(p.target, p.source, 0.01);
  for (std::size_t l = 0; l < p.target.num_layers(); ++l) {
    const auto& t = p.target.layers()[l];
    for (Eigen::Index i = 0; i < t.weight.size(); ++i) {
      const float expected = 0.01f * p.source.layers()[l].weight.data()[i] +
                             0.99f * before.layers()[l].weight.data()[i];
      EXPECT_FLOAT_EQ(t.weight.data()[i], expected);
    }
    for (Eigen::Index i = 0; i < t.bias.size(); ++i) {
      EXPECT_FLOAT_EQ(t.bias[i], 0.01f * p.source.layers()[l].bias[i] + 0.99f * before.layers()[l].bias[i]);
    }
  }
}

TEST(Polyak, HardUpdateCopiesAndChecksShapes) {
  Pair p = make_pair_of_nets();
  hard_update(p.target, p.source);
  EXPECT_EQ(p.target.layers()[1].weight, p.source.layers()[1].weight);
  Mlp other({6, 4, 3}, Activation::kTanh);
  Mlp other_activation({6, 5, 3}, Activation::kSigmoid);
  EXPECT_THROW(hard_update(other, p.source), std::invalid_argument);
  EXPECT_THROW(polyak_update(other, p.source, 0.5), std::invalid_argument);
  EXPECT_THROW(polyak_update(other_activation, p.source, 0.5), std::invalid_argument);
  EXPECT_THROW(polyak_update(p.target, p.source, 1.5), std::invalid_argument);
  EXPECT_THROW(polyak_update(p.target, p.source, -0.1), std::invalid_argument);
}

TEST(Finite, DetectsNanAndInf) {
  Pair p = make_pair_of_nets();
  EXPECT_TRUE(all_finite(p.target));
  p.target.layer(1).bias[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(all_finite(p.target));
  MlpGradients g(p.source);
  EXPECT_TRUE(all_finite(g));
  g.layers[0].weight(3, 1) = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(all_finite(g));
}

}  // namespace
}  // namespace dtec::nn
