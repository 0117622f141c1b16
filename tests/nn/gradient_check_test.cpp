/// Analytic gradients against central finite differences, in double.
///
/// Tolerance: with step h = 1e-5 the central difference (L(θ+h) − L(θ−h))/2h
/// has truncation error ≈ h²·|L'''|/6 ≈ 1e-11 and rounding error
/// ≈ ε·|L|/h ≈ 1e-16/1e-5 = 1e-11 for the O(1) losses here, so a correct
/// analytic gradient agrees to ~1e-10. We accept
///   |analytic − numeric| ≤ 1e-6·max(|analytic|, |numeric|) + 1e-9,
/// four orders above that noise, while any real bug (a missing factor, a
/// transposed product, a wrong activation derivative) is an O(1) relative
/// error. The 1e-9 floor covers entries that are exactly zero analytically
/// (dead ReLU units), where the numeric value is pure rounding noise.
///
/// ReLU has a kink at 0; a difference across it is not a derivative. Each
/// case therefore asserts that no hidden pre-activation lies within 1e-4 of
/// 0, more than any h-perturbation of one parameter or input can move it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "dtec/nn/loss.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {
namespace {

using Matrix = MlpD::Matrix;
using Vector = MlpD::Vector;

constexpr double kStep = 1e-5;
constexpr double kRelTol = 1e-6;
constexpr double kAbsTol = 1e-9;
constexpr double kKinkMargin = 1e-4;

Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = rng.normal();
  return m;
}

/// Smallest |z| over the hidden pre-activations of `net` on `x`, by an
/// independent plain-Eigen forward pass.
double min_hidden_preactivation(const MlpD& net, const Matrix& x) {
  double smallest = std::numeric_limits<double>::infinity();
  Matrix a = x;
  for (std::size_t l = 0; l + 1 < net.num_layers(); ++l) {
    const Matrix z = (net.layers()[l].weight * a).colwise() + net.layers()[l].bias;
    smallest = std::min(smallest, z.cwiseAbs().minCoeff());
    a = z.cwiseMax(0.0);
  }
  return smallest;
}

/// Central difference of `loss` with respect to the scalar `*theta`.
double numeric_derivative(double* theta, const std::function<double()>& loss) {
  const double saved = *theta;
  *theta = saved + kStep;
  const double up = loss();
  *theta = saved - kStep;
  const double down = loss();
  *theta = saved;
  return (up - down) / (2.0 * kStep);
}

/// Compares every entry of `analytic` with the central difference of `loss`
/// with respect to the matching entry of `values`.
void expect_matches_numeric(const Matrix& analytic, double* values, const std::function<double()>& loss,
                            const std::string& what) {
  int checked = 0;
  for (Eigen::Index i = 0; i < analytic.size(); ++i) {
    const double a = analytic.data()[i];
    const double n = numeric_derivative(values + i, loss);
    EXPECT_LE(std::abs(a - n), kRelTol * std::max(std::abs(a), std::abs(n)) + kAbsTol)
        << what << " entry " << i << ": analytic " << a << ", numeric " << n;
    ++checked;
  }
  EXPECT_GT(checked, 0) << what;
}

/// Checks ∂loss/∂W, ∂loss/∂b of every layer of `net` against differences.
void expect_parameter_gradients(MlpD& net, const MlpGradientsD& grads,
                                const std::function<double()>& loss, const std::string& what) {
  for (std::size_t l = 0; l < net.num_layers(); ++l) {
    expect_matches_numeric(grads.layers[l].weight, net.layer(l).weight.data(), loss,
                           what + " dW" + std::to_string(l));
    expect_matches_numeric(grads.layers[l].bias, net.layer(l).bias.data(), loss,
                           what + " db" + std::to_string(l));
  }
}

class GradientCheck : public ::testing::TestWithParam<Activation> {};

/// (a) Critic-style loss L = (1/n) Σ_i w_i Σ_j (y_ji − f(x_i)_j)², per-sample
/// weights w_i as in prioritised replay; checks ∂L/∂W, ∂L/∂b and ∂L/∂x.
TEST_P(GradientCheck, WeightedSquaredErrorLoss) {
  const Activation activation = GetParam();
  Rng rng(11, static_cast<std::uint64_t>(activation));
  // Fan-in init on the last layer as well, so that no gradient is tiny
  // relative to the absolute floor.
  MlpD net({5, 7, 6, 3}, activation, rng, MlpInit{std::nullopt});
  const Eigen::Index n = 4;
  Matrix x = random_matrix(5, n, rng);
  const Matrix y = random_matrix(3, n, rng);
  Vector w(n);
  for (Eigen::Index i = 0; i < n; ++i) w[i] = rng.uniform(0.2, 2.0);
  ASSERT_GT(min_hidden_preactivation(net, x), kKinkMargin) << "seed puts a ReLU at its kink";

  MlpWorkspaceD ws(net, n);
  Matrix d_pred;
  const auto loss = [&]() {
    MlpWorkspaceD scratch(net, n);
    Matrix unused;
    return weighted_squared_error<double>(net.forward(x, scratch), y, w, unused);
  };
  weighted_squared_error<double>(net.forward(x, ws), y, w, d_pred);
  MlpGradientsD grads(net);
  Matrix d_input;
  net.backward(ws, d_pred, grads, &d_input);

  expect_parameter_gradients(net, grads, loss, to_string(activation));
  expect_matches_numeric(d_input, x.data(), loss, std::string(to_string(activation)) + " dx");

  // The input-only pass gives the same ∂L/∂x.
  Matrix d_input_only;
  net.backward_input(ws, d_pred, d_input_only);
  EXPECT_EQ(d_input_only, d_input);
}

/// (b) Actor-style objective J = −(1/n) Σ_i Q(s_i, μ(s_i)) through a critic:
/// actor forward → critic forward on [s; a] → critic backward_input for
/// ∂J/∂[s; a] → actor backward with ∂J/∂a. Checks the actor's parameter
/// gradients and the total ∂J/∂s (critic path + actor path).
TEST_P(GradientCheck, ActorObjectiveThroughCritic) {
  const Activation activation = GetParam();
  Rng rng(23, static_cast<std::uint64_t>(activation));
  const Eigen::Index state_dim = 4, action_dim = 2, n = 5;
  MlpD actor({state_dim, 6, 5, action_dim}, activation, rng, MlpInit{std::nullopt});
  MlpD critic({state_dim + action_dim, 7, 6, 1}, Activation::kIdentity, rng, MlpInit{std::nullopt});
  Matrix s = random_matrix(state_dim, n, rng);

  MlpWorkspaceD actor_ws(actor, n), critic_ws(critic, n);
  Matrix critic_input(state_dim + action_dim, n);
  const auto run_forward = [&](MlpWorkspaceD& aws, MlpWorkspaceD& cws) {
    critic_input.topRows(state_dim) = s;
    critic_input.bottomRows(action_dim) = actor.forward(s, aws);
    return critic.forward(critic_input, cws).mean();
  };
  const auto objective = [&]() {
    MlpWorkspaceD aws(actor, n), cws(critic, n);
    return -run_forward(aws, cws);
  };

  run_forward(actor_ws, critic_ws);
  ASSERT_GT(min_hidden_preactivation(actor, s), kKinkMargin) << "seed puts a ReLU at its kink";
  ASSERT_GT(min_hidden_preactivation(critic, critic_input), kKinkMargin)
      << "seed puts a ReLU at its kink";

  const Matrix d_q = Matrix::Constant(1, n, -1.0 / static_cast<double>(n));
  Matrix d_critic_input;
  critic.backward_input(critic_ws, d_q, d_critic_input);
  MlpGradientsD actor_grads(actor);
  Matrix d_state_via_actor;
  actor.backward(actor_ws, d_critic_input.bottomRows(action_dim), actor_grads, &d_state_via_actor);

  expect_parameter_gradients(actor, actor_grads, objective,
                             std::string("actor ") + to_string(activation));
  const Matrix d_state = d_critic_input.topRows(state_dim) + d_state_via_actor;
  expect_matches_numeric(d_state, s.data(), objective, std::string("actor ") + to_string(activation) + " ds");
}

INSTANTIATE_TEST_SUITE_P(OutputActivations, GradientCheck,
                         ::testing::Values(Activation::kIdentity, Activation::kTanh,
                                           Activation::kSigmoid),
                         [](const ::testing::TestParamInfo<Activation>& info) {
                           return std::string(to_string(info.param));
                         });

TEST(WeightedSquaredError, EqualsHandValue) {
  // Two samples, one output: w = (1, 3), ŷ − y = (1, −2):
  // L = (1·1 + 3·4)/2 = 6.5; ∂L/∂ŷ = (2/2)·w·(ŷ − y) = (1, −6).
  Matrix pred(1, 2), target(1, 2);
  pred << 2, 0;
  target << 1, 2;
  Vector w(2);
  w << 1, 3;
  Matrix d;
  EXPECT_DOUBLE_EQ(weighted_squared_error<double>(pred, target, w, d), 6.5);
  EXPECT_DOUBLE_EQ(d(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(d(0, 1), -6.0);
  EXPECT_THROW(weighted_squared_error<double>(pred, target, Vector::Ones(3), d), std::invalid_argument);
}

}  // namespace
}  // namespace dtec::nn
