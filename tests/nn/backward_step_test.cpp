// BasicMlp::backward_step (backward, Adam and the soft target update fused
// layer by layer) against the three steps run one after the other: the same
// bits, for every output activation, with and without a target, at the end
// points of τ, with clipping (where it falls back) and over several steps;
// and backward_input restricted to the last input rows; nets interleaved on
// one thread share no scratch.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dtec/nn/adam.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/nn/polyak.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {
namespace {

Mlp::Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Mlp::Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.normal());
  return m;
}

void expect_same(const std::vector<Mlp::Layer>& a, const std::vector<Mlp::Layer>& b,
                 const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t l = 0; l < a.size(); ++l) {
    EXPECT_EQ(a[l].weight, b[l].weight) << what << ", layer " << l << " weight";
    EXPECT_EQ(a[l].bias, b[l].bias) << what << ", layer " << l << " bias";
  }
}

struct Case {
  std::vector<Eigen::Index> sizes;
  Activation activation;
  Eigen::Index batch;
  bool with_target;
  double tau;
  double max_grad_norm;
};

class BackwardStep : public ::testing::TestWithParam<Case> {};

TEST_P(BackwardStep, EqualsBackwardThenAdamThenPolyakBitForBit) {
  const Case& c = GetParam();
  Rng rng(11);
  Mlp net(c.sizes, c.activation, rng, MlpInit{std::nullopt});
  Mlp target(c.sizes, c.activation, rng, MlpInit{std::nullopt});
  Mlp net2 = net, target2 = target;
  const AdamConfig config{.learning_rate = 1e-2, .max_grad_norm = c.max_grad_norm};
  Adam adam(net, config), adam2(net2, config);
  MlpWorkspace ws(net, c.batch), ws2(net2, c.batch);
  MlpGradients grads(net), grads2(net2);
  Mlp::Matrix d_in, d_in2;
  for (int step = 0; step < 3; ++step) {  // moments and bias corrections past step 1
    const Mlp::Matrix x = random_matrix(net.input_size(), c.batch, rng);
    const Mlp::Matrix d_out = random_matrix(net.output_size(), c.batch, rng);
    net.forward(x, ws);
    net.backward_step(ws, d_out, grads, adam, c.with_target ? &target : nullptr, c.tau, &d_in);
    net2.forward(x, ws2);
    net2.backward(ws2, d_out, grads2, &d_in2);
    adam2.step(net2, grads2);
    if (c.with_target) polyak_update(target2, net2, c.tau);
  }
  expect_same(net.layers(), net2.layers(), "parameters");
  expect_same(target.layers(), target2.layers(), "target");
  if (c.max_grad_norm > 0.0) {
    expect_same(grads.layers, grads2.layers, "gradients");  // clipping fills them
  } else {
    expect_same(grads.layers, MlpGradients(net).layers, "untouched gradients");
  }
  expect_same(adam.first_moment(), adam2.first_moment(), "first moment");
  expect_same(adam.second_moment(), adam2.second_moment(), "second moment");
  EXPECT_EQ(adam.steps(), adam2.steps());
  EXPECT_EQ(d_in, d_in2);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BackwardStep,
    ::testing::Values(
        // Layers of more than one chunk (1024 elements) and a ragged tail.
        Case{{7, 60, 45, 3}, Activation::kTanh, 5, true, 0.01, 0.0},
        Case{{7, 60, 45, 1}, Activation::kIdentity, 4, true, 0.3, 0.0},
        Case{{5, 40, 2}, Activation::kSigmoid, 3, false, 0.0, 0.0},
        Case{{5, 40, 2}, Activation::kTanh, 3, true, 0.0, 0.0},
        Case{{5, 40, 2}, Activation::kTanh, 3, true, 1.0, 0.0},
        Case{{7, 60, 45, 3}, Activation::kTanh, 5, true, 0.01, 0.5},  // clipping
        // The DDPG actor's shape, batch 64.
        Case{{57, 256, 256, 256, 16}, Activation::kTanh, 64, true, 0.01, 0.0}));

TEST(BackwardStep, BadArgumentsChangeNothing) {
  Rng rng(3);
  Mlp net({4, 6, 2}, Activation::kTanh, rng);
  const Mlp before = net;
  Mlp other({4, 7, 2}, Activation::kTanh, rng);
  Adam adam(net);
  MlpWorkspace ws(net, 3);
  MlpGradients grads(net);
  const Mlp::Matrix d_out = Mlp::Matrix::Ones(2, 3);
  EXPECT_THROW(net.backward_step(ws, d_out, grads, adam), std::invalid_argument);  // no forward
  net.forward(Mlp::Matrix::Ones(4, 3), ws);
  EXPECT_THROW(net.backward_step(ws, Mlp::Matrix::Ones(2, 2), grads, adam), std::invalid_argument);
  EXPECT_THROW(net.backward_step(ws, d_out, grads, adam, &other, 0.1), std::invalid_argument);
  Mlp target = net;
  EXPECT_THROW(net.backward_step(ws, d_out, grads, adam, &target, 1.5), std::invalid_argument);
  MlpGradients wrong(other);
  EXPECT_THROW(net.backward_step(ws, d_out, wrong, adam), std::invalid_argument);
  EXPECT_EQ(adam.steps(), 0u);
  expect_same(net.layers(), before.layers(), "parameters");
}

// Every scratch buffer of a pass is its workspace's: a net trained while
// another net of other shapes trains on the same thread, passes interleaved,
// ends with the same bits as one trained alone.
TEST(BackwardStep, InterleavedNetsOnOneThreadShareNoScratch) {
  const std::vector<Eigen::Index> sizes{57, 256, 256, 16}, other_sizes{73, 200, 1};
  constexpr Eigen::Index kBatch = 64;
  Rng rng(21);
  const Mlp net0(sizes, Activation::kTanh, rng);
  Mlp other(other_sizes, Activation::kIdentity, rng);
  std::vector<Mlp::Matrix> xs, ds;
  for (int step = 0; step < 3; ++step) {
    xs.push_back(random_matrix(sizes.front(), kBatch, rng));
    ds.push_back(random_matrix(sizes.back(), kBatch, rng));
  }
  const Mlp::Matrix other_x = random_matrix(other_sizes.front(), 48, rng);
  const Mlp::Matrix other_d = random_matrix(1, 48, rng);
  const auto train = [&](bool interleave) {
    Mlp net = net0, target = net0;
    Adam adam(net, AdamConfig{.learning_rate = 1e-3});
    MlpWorkspace ws(net, kBatch);
    MlpGradients grads(net);
    Adam other_adam(other);
    MlpWorkspace other_ws(other, 48);
    MlpGradients other_grads(other);
    Mlp::Matrix d_in;
    for (std::size_t step = 0; step < xs.size(); ++step) {
      net.forward(xs[step], ws);
      if (interleave) other.forward(other_x, other_ws);
      net.backward_step(ws, ds[step], grads, adam, &target, 0.05, &d_in);
      if (interleave) other.backward_step(other_ws, other_d, other_grads, other_adam);
    }
    return std::pair{net, d_in};
  };
  const auto [alone, d_alone] = train(false);
  const auto [interleaved, d_interleaved] = train(true);
  expect_same(alone.layers(), interleaved.layers(), "parameters");
  EXPECT_EQ(d_alone, d_interleaved);
}

TEST(BackwardInput, LastRowsEqualTheFullGradientsRows) {
  Rng rng(5);
  const Mlp critic({9 + 3, 20, 20, 1}, Activation::kIdentity, rng, MlpInit{std::nullopt});
  MlpWorkspace ws(critic, 6);
  critic.forward(random_matrix(12, 6, rng), ws);
  const Mlp::Matrix d_q = random_matrix(1, 6, rng);
  Mlp::Matrix full, action_rows;
  critic.backward_input(ws, d_q, full);
  critic.backward_input(ws, d_q, action_rows, 9);
  ASSERT_EQ(action_rows.rows(), 3);
  ASSERT_EQ(action_rows.cols(), 6);
  // The same sums over the same terms; the kernel may split them differently.
  EXPECT_TRUE(action_rows.isApprox(full.bottomRows(3), 1e-6f)) << action_rows << "\n\n"
                                                               << full.bottomRows(3);
  EXPECT_THROW(critic.backward_input(ws, d_q, action_rows, 12), std::invalid_argument);
  EXPECT_THROW(critic.backward_input(ws, d_q, action_rows, -1), std::invalid_argument);
}

}  // namespace
}  // namespace dtec::nn
