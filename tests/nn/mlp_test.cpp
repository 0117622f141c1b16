#include "dtec/nn/mlp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "dtec/util/rng.hpp"

#if defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#endif

namespace dtec::nn {
namespace {

/// The 2-2-1 net of the hand computations below:
///   W1 = [1 −2; 0.5 1], b1 = [0.5, −1], W2 = [2 −1], b2 = 0.25.
Mlp tiny_net(Activation output) {
  Mlp net({2, 2, 1}, output);
  net.layer(0).weight << 1.0f, -2.0f, 0.5f, 1.0f;
  net.layer(0).bias << 0.5f, -1.0f;
  net.layer(1).weight << 2.0f, -1.0f;
  net.layer(1).bias << 0.25f;
  return net;
}

/// Two samples as columns: x1 = (1, 2) gives z1 = (−2.5, 1.5), h = (0, 1.5),
/// z2 = −1.25 (one ReLU off, one on); x2 = (3, 1) gives z1 = (1.5, 1.5),
/// h = (1.5, 1.5), z2 = 1.75.
Mlp::Matrix tiny_input() {
  Mlp::Matrix x(2, 2);
  x << 1.0f, 3.0f,
       2.0f, 1.0f;
  return x;
}

struct HandCase {
  Activation activation;
  double y1, y2;  // outputs for x1, x2: f(−1.25), f(1.75)
};

class MlpHand : public ::testing::TestWithParam<HandCase> {};

TEST_P(MlpHand, ForwardEqualsHandValues) {
  const HandCase c = GetParam();
  const Mlp net = tiny_net(c.activation);
  MlpWorkspace ws(net, 4);
  const Mlp::Matrix y = net.forward(tiny_input(), ws);
  ASSERT_EQ(y.rows(), 1);
  ASSERT_EQ(y.cols(), 2);
  // Exact in binary for identity; Eigen's float tanh/logistic are within a
  // few ulp, far inside 1e-6.
  EXPECT_NEAR(y(0, 0), c.y1, 1e-6);
  EXPECT_NEAR(y(0, 1), c.y2, 1e-6);
  EXPECT_EQ(ws.batch(), 2);
}

TEST_P(MlpHand, InferEqualsForwardColumn) {
  const HandCase c = GetParam();
  const Mlp net = tiny_net(c.activation);
  MlpWorkspace ws(net, 1);
  Mlp::Vector y(1);
  const Mlp::Matrix x = tiny_input();
  net.infer(x.col(0), y, ws);
  EXPECT_NEAR(y(0), c.y1, 1e-6);
  net.infer(x.col(1), y, ws);
  EXPECT_NEAR(y(0), c.y2, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Activations, MlpHand,
                         ::testing::Values(HandCase{Activation::kIdentity, -1.25, 1.75},
                                           HandCase{Activation::kTanh, -0.8482836399575129,
                                                    0.9413755384972874},
                                           HandCase{Activation::kSigmoid, 0.22270013882530884,
                                                    0.8519528019683106}));

TEST(Mlp, BackwardEqualsHandValues) {
  // d_output = (1, 1): δ2 = (1, 1); ∂W2 = δ2·hᵀ = (1.5, 3); ∂b2 = 2.
  // δ1 = W2ᵀδ2 ⊙ 1[z1 > 0] = (0, −1) and (2, −1); ∂W1 = δ1·xᵀ =
  // [6 2; −4 −3]; ∂b1 = (2, −2); ∂x = W1ᵀδ1 = (−0.5, −1) and (1.5, −5).
  const Mlp net = tiny_net(Activation::kIdentity);
  MlpWorkspace ws(net, 2);
  MlpGradients grads(net);
  Mlp::Matrix d_input;
  net.forward(tiny_input(), ws);
  net.backward(ws, Mlp::Matrix::Ones(1, 2), grads, &d_input);
  Mlp::Matrix dw1(2, 2), dw2(1, 2), dx(2, 2);
  dw1 << 6, 2, -4, -3;
  dw2 << 1.5, 3;
  dx << -0.5, 1.5,
        -1, -5;
  EXPECT_EQ(grads.layers[0].weight, dw1);
  Mlp::Vector db1(2);
  db1 << 2, -2;
  EXPECT_EQ(grads.layers[0].bias, db1);
  EXPECT_EQ(grads.layers[1].weight, dw2);
  EXPECT_EQ(grads.layers[1].bias(0), 2.0f);
  EXPECT_EQ(d_input, dx);

  Mlp::Matrix d_input_only;
  net.backward_input(ws, Mlp::Matrix::Ones(1, 2), d_input_only);
  EXPECT_EQ(d_input_only, dx);
}

TEST(Mlp, SmallerBatchesReuseTheWorkspace) {
  Rng rng(3);
  const Mlp net({5, 8, 3}, Activation::kTanh, rng);
  MlpWorkspace ws(net, 16);
  Mlp::Matrix x(5, 16);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(rng.normal());
  const Mlp::Matrix full = net.forward(x, ws);
  const Mlp::Matrix part = net.forward(x.leftCols(7), ws);
  ASSERT_EQ(part.cols(), 7);
  // Equal up to rounding, not bitwise: Eigen picks its product kernel (and
  // hence the summation order) by size, so a sample's output may differ in
  // the last bits between batch sizes.
  EXPECT_TRUE(part.isApprox(full.leftCols(7), 1e-6f));
  // A row-major sample-per-row buffer passes as its transpose.
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = x.transpose();
  const Mlp::Matrix from_rows = net.forward(rows.transpose(), ws);
  EXPECT_TRUE(from_rows.isApprox(full, 1e-6f));
}

TEST(Mlp, SameSeedSameNetAndOutputs) {
  Rng a(42, 7), b(42, 7), c(43, 7);
  const Mlp na({57, 64, 16}, Activation::kTanh, a);
  const Mlp nb({57, 64, 16}, Activation::kTanh, b);
  const Mlp nc({57, 64, 16}, Activation::kTanh, c);
  for (std::size_t l = 0; l < na.num_layers(); ++l) {
    EXPECT_EQ(na.layers()[l].weight, nb.layers()[l].weight);
    EXPECT_EQ(na.layers()[l].bias, nb.layers()[l].bias);
  }
  EXPECT_NE(na.layers()[0].weight, nc.layers()[0].weight);
  Rng input_rng(1);
  Mlp::Matrix x(57, 8);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(input_rng.normal());
  MlpWorkspace wa(na, 8), wb(nb, 8);
  EXPECT_EQ(Mlp::Matrix(na.forward(x, wa)), Mlp::Matrix(nb.forward(x, wb)));
}

TEST(Mlp, InitialisationFollowsTheDocumentedScheme) {
  Rng rng(5);
  const Mlp net({57, 256, 256, 16}, Activation::kTanh, rng);
  for (std::size_t l = 0; l < net.num_layers(); ++l) {
    const bool last = l + 1 == net.num_layers();
    const double bound = last ? 3e-3 : 1.0 / std::sqrt(static_cast<double>(net.layer_sizes()[l]));
    const auto& layer = net.layers()[l];
    EXPECT_LE(layer.weight.cwiseAbs().maxCoeff(), bound);
    EXPECT_LE(layer.bias.cwiseAbs().maxCoeff(), bound);
    // Uniform on (−b, b): the largest of thousands of draws is close to b,
    // and the mean is close to 0 (σ of the mean = b/√(3n)).
    EXPECT_GT(layer.weight.cwiseAbs().maxCoeff(), 0.99 * bound);
    EXPECT_LT(std::abs(layer.weight.mean()), 5.0 * bound / std::sqrt(3.0 * layer.weight.size()));
  }
  // The fan-in rule on the last layer too when asked.
  Rng rng2(5);
  const Mlp fan_in({57, 256, 16}, Activation::kIdentity, rng2, MlpInit{std::nullopt});
  EXPECT_GT(fan_in.layers()[1].weight.cwiseAbs().maxCoeff(), 0.05);
  // The float net of a seed is the rounded double net of that seed.
  Rng r3(9), r4(9);
  const Mlp f({4, 3, 2}, Activation::kIdentity, r3);
  const MlpD d({4, 3, 2}, Activation::kIdentity, r4);
  EXPECT_EQ(f.layers()[0].weight, d.layers()[0].weight.cast<float>());
}

TEST(Mlp, RejectsBadShapes) {
  EXPECT_THROW(Mlp({4}, Activation::kIdentity), std::invalid_argument);
  EXPECT_THROW(Mlp({4, 0, 2}, Activation::kIdentity), std::invalid_argument);
  EXPECT_THROW(Mlp({4, 2}, static_cast<Activation>(9)), std::invalid_argument);
  Rng rng(1);
  const Mlp net({3, 4, 2}, Activation::kIdentity, rng);
  const Mlp other({3, 5, 2}, Activation::kIdentity, rng);
  EXPECT_THROW(MlpWorkspace(net, 0), std::invalid_argument);
  MlpWorkspace ws(net, 4);
  MlpWorkspace other_ws(other, 4);
  MlpGradients grads(net);
  MlpGradients other_grads(other);
  EXPECT_THROW(net.forward(Mlp::Matrix::Zero(2, 4), ws), std::invalid_argument);  // wrong rows
  EXPECT_THROW(net.forward(Mlp::Matrix::Zero(3, 5), ws), std::invalid_argument);  // batch > max
  EXPECT_THROW(net.forward(Mlp::Matrix::Zero(3, 4), other_ws), std::invalid_argument);
  // backward before any forward
  EXPECT_THROW(net.backward(ws, Mlp::Matrix::Zero(2, 4), grads), std::invalid_argument);
  net.forward(Mlp::Matrix::Zero(3, 4), ws);
  EXPECT_THROW(net.backward(ws, Mlp::Matrix::Zero(2, 3), grads), std::invalid_argument);
  EXPECT_THROW(net.backward(ws, Mlp::Matrix::Zero(2, 4), other_grads), std::invalid_argument);
  EXPECT_NO_THROW(net.backward(ws, Mlp::Matrix::Zero(2, 4), grads));
  // infer invalidates the stored batch
  Mlp::Vector y(2);
  net.infer(Mlp::Vector::Zero(3), y, ws);
  EXPECT_EQ(ws.batch(), 0);
  EXPECT_THROW(net.backward(ws, Mlp::Matrix::Zero(2, 4), grads), std::invalid_argument);
  EXPECT_THROW(net.infer(Mlp::Vector::Zero(2), y, ws), std::invalid_argument);
}

#if defined(__x86_64__) || defined(_M_X64)
TEST(Mlp, FlushesSubnormalsOnlyInsideItsPasses) {
  // 1e-30 · 1e-10 = 1e-40 is subnormal in float: the pass flushes it to 0
  // (subnormal arithmetic is ~100× slower), and the caller's floating-point
  // mode is the same afterwards.
  Mlp net({1, 1}, Activation::kIdentity);
  net.layer(0).weight << 1e-30f;
  MlpWorkspace ws(net, 1);
  const unsigned before = _mm_getcsr();
  const Mlp::Matrix y = net.forward(Mlp::Matrix::Constant(1, 1, 1e-10f), ws);
  EXPECT_EQ(_mm_getcsr(), before);
  EXPECT_EQ(y(0, 0), 0.0f);
  volatile float a = 1e-30f, b = 1e-10f;
  EXPECT_GT(a * b, 0.0f) << "the test's own arithmetic keeps subnormals";
}
#endif

TEST(Mlp, CountsParameters) {
  const Mlp actor({57, 256, 256, 256, 16}, Activation::kTanh);
  EXPECT_EQ(actor.num_parameters(), 57 * 256 + 256 + 2 * (256 * 256 + 256) + 256 * 16 + 16);
  EXPECT_EQ(actor.input_size(), 57);
  EXPECT_EQ(actor.output_size(), 16);
  EXPECT_EQ(actor.num_layers(), 4u);
}

}  // namespace
}  // namespace dtec::nn
