#include "dtec/nn/adam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dtec/nn/finite.hpp"
#include "dtec/nn/loss.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {
namespace {

/// A 2-1 linear net: three parameters (w1, w2, b), easy to update by hand.
Mlp linear_net() {
  Mlp net({2, 1}, Activation::kIdentity);
  net.layer(0).weight << 0.5f, -1.0f;
  net.layer(0).bias << 2.0f;
  return net;
}

TEST(Adam, FirstStepEqualsHandValue) {
  // t = 1: m = (1−β₁)g, v = (1−β₂)g², m̂ = g, v̂ = g², so
  // θ₁ = θ₀ − α·g/(|g| + ε): a step of α against the sign of g.
  Mlp net = linear_net();
  Adam adam(net, AdamConfig{.learning_rate = 0.01});
  MlpGradients g(net);
  g.layers[0].weight << 0.5f, -4.0f;
  g.layers[0].bias << 1e-3f;
  adam.step(net, g);
  EXPECT_EQ(adam.steps(), 1u);
  EXPECT_NEAR(net.layers()[0].weight(0, 0), 0.5 - 0.01 * 0.5 / (0.5 + 1e-8), 1e-7);
  EXPECT_NEAR(net.layers()[0].weight(0, 1), -1.0 + 0.01 * 4.0 / (4.0 + 1e-8), 1e-7);
  EXPECT_NEAR(net.layers()[0].bias(0), 2.0 - 0.01 * 1e-3 / (1e-3 + 1e-8), 1e-7);
  EXPECT_NEAR(adam.first_moment()[0].weight(0, 1), 0.1 * -4.0, 1e-7);
  EXPECT_NEAR(adam.second_moment()[0].weight(0, 1), 0.001 * 16.0, 1e-9);
}

TEST(Adam, SecondStepUsesBiasCorrection) {
  // Hand-computed in double: g₁ = 0.5 then g₂ = −0.25 on w1 = 0.5, α = 0.1.
  //   m = 0.9·0.05 + 0.1·(−0.25) = 0.02;  m̂ = 0.02/(1 − 0.81) = 0.105263…
  //   v = 0.999·0.00025 + 0.001·0.0625 = 0.00031225;  v̂ = v/(1 − 0.998001)
  //   θ₂ = θ₁ − 0.1·m̂/(√v̂ + ε)
  MlpD net({1, 1}, Activation::kIdentity);
  net.layer(0).weight << 0.5;
  AdamD adam(net, AdamConfig{.learning_rate = 0.1});
  MlpGradientsD g(net);
  g.layers[0].weight << 0.5;
  adam.step(net, g);
  const double theta1 = 0.5 - 0.1 * 0.5 / (0.5 + 1e-8);
  EXPECT_NEAR(net.layers()[0].weight(0, 0), theta1, 1e-15);
  g.layers[0].weight << -0.25;
  adam.step(net, g);
  const double m_hat = 0.02 / (1.0 - 0.81);
  const double v_hat = 0.00031225 / (1.0 - 0.998001);
  EXPECT_NEAR(net.layers()[0].weight(0, 0), theta1 - 0.1 * m_hat / (std::sqrt(v_hat) + 1e-8), 1e-12);
}

TEST(Adam, ClippingScalesTheGradient) {
  // ‖g‖ = 5 clipped to 1 gives the update of g/5 exactly (Adam's first step
  // is scale-free, so compare second steps, where the moments' ratio shows).
  Mlp clipped_net = linear_net(), scaled_net = linear_net();
  Adam clipped(clipped_net, AdamConfig{.learning_rate = 0.01, .max_grad_norm = 1.0});
  Adam plain(scaled_net, AdamConfig{.learning_rate = 0.01});
  MlpGradients g(clipped_net), g_scaled(scaled_net), g2(clipped_net);
  g.layers[0].weight << 3.0f, 4.0f;
  g.layers[0].bias << 0.0f;
  EXPECT_DOUBLE_EQ(global_norm(g), 5.0);
  g_scaled.layers[0].weight = g.layers[0].weight / 5.0f;
  g_scaled.layers[0].bias.setZero();
  g2.layers[0].weight << 0.1f, -0.2f;  // below the threshold: unclipped
  g2.layers[0].bias << 0.05f;
  clipped.step(clipped_net, g);
  plain.step(scaled_net, g_scaled);
  clipped.step(clipped_net, g2);
  plain.step(scaled_net, g2);
  EXPECT_TRUE(clipped_net.layers()[0].weight.isApprox(scaled_net.layers()[0].weight, 1e-6f));
  EXPECT_TRUE(clipped.second_moment()[0].weight.isApprox(plain.second_moment()[0].weight, 1e-5f));
  EXPECT_NEAR(clipped_net.layers()[0].bias(0), scaled_net.layers()[0].bias(0), 1e-7);
}

TEST(Adam, FitsASmallRegression) {
  // y = sin x on 64 points of [−π, π], full-batch, 1-32-32-1 net, α = 1e-2.
  // The initial loss is mean sin² ≈ 0.5 (the DDPG final-layer init starts
  // the output near 0); a working optimiser ends far below 1e-2 (≈2e-4 here),
  // a broken one (wrong sign, no bias correction blow-up) does not.
  Rng rng(2024);
  Mlp net({1, 32, 32, 1}, Activation::kIdentity, rng);
  Adam adam(net, AdamConfig{.learning_rate = 1e-2});
  const Eigen::Index n = 64;
  Mlp::Matrix x(1, n), y(1, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(0, i) = static_cast<float>(-std::numbers::pi + 2.0 * std::numbers::pi * static_cast<double>(i) / (n - 1));
    y(0, i) = std::sin(x(0, i));
  }
  const Mlp::Vector w = Mlp::Vector::Ones(n);
  MlpWorkspace ws(net, n);
  MlpGradients grads(net);
  Mlp::Matrix d_pred(1, n);
  const double initial = weighted_squared_error<float>(net.forward(x, ws), y, w, d_pred);
  double loss = initial;
  for (int step = 0; step < 500; ++step) {
    loss = weighted_squared_error<float>(net.forward(x, ws), y, w, d_pred);
    net.backward(ws, d_pred, grads);
    adam.step(net, grads);
  }
  EXPECT_GT(initial, 0.4);
  EXPECT_LT(loss, 1e-2);
  EXPECT_TRUE(all_finite(net));
  EXPECT_TRUE(all_finite(adam));
  EXPECT_EQ(adam.steps(), 500u);
}

TEST(Adam, RejectsBadConfigAndShapes) {
  const Mlp net = linear_net();
  EXPECT_THROW(Adam(net, AdamConfig{.learning_rate = 0.0}), std::invalid_argument);
  EXPECT_THROW(Adam(net, AdamConfig{.beta1 = 1.0}), std::invalid_argument);
  EXPECT_THROW(Adam(net, AdamConfig{.beta2 = -0.1}), std::invalid_argument);
  EXPECT_THROW(Adam(net, AdamConfig{.epsilon = 0.0}), std::invalid_argument);
  EXPECT_THROW(Adam(net, AdamConfig{.max_grad_norm = -1.0}), std::invalid_argument);
  Adam adam(net);
  EXPECT_THROW(adam.set_learning_rate(-1.0), std::invalid_argument);
  adam.set_learning_rate(0.5);
  EXPECT_DOUBLE_EQ(adam.config().learning_rate, 0.5);
  Mlp other({2, 3, 1}, Activation::kIdentity);
  MlpGradients other_grads(other);
  EXPECT_THROW(adam.step(other, other_grads), std::invalid_argument);
  Mlp same = linear_net();
  EXPECT_THROW(adam.step(same, other_grads), std::invalid_argument);
}

}  // namespace
}  // namespace dtec::nn
