#include "dtec/nn/serialize.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "dtec/nn/adam.hpp"
#include "dtec/nn/loss.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {
namespace {

Mlp::Matrix random_input(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  Rng rng(seed);
  Mlp::Matrix x(rows, cols);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(rng.normal());
  return x;
}

std::string saved(const Mlp& net) {
  std::ostringstream out(std::ios::binary);
  save(out, net);
  return out.str();
}

TEST(Serialize, MlpRoundTripReproducesOutputsExactly) {
  Rng rng(77);
  const Mlp net({57, 64, 64, 16}, Activation::kTanh, rng);
  Mlp loaded({57, 64, 64, 16}, Activation::kTanh);
  std::istringstream in(saved(net), std::ios::binary);
  load(in, loaded);
  const Mlp::Matrix x = random_input(57, 9, 1);
  MlpWorkspace a(net, 9), b(loaded, 9);
  EXPECT_EQ(Mlp::Matrix(net.forward(x, a)), Mlp::Matrix(loaded.forward(x, b)));
  for (std::size_t l = 0; l < net.num_layers(); ++l) {
    EXPECT_EQ(net.layers()[l].weight, loaded.layers()[l].weight);
    EXPECT_EQ(net.layers()[l].bias, loaded.layers()[l].bias);
  }
}

TEST(Serialize, HeaderIsLittleEndian) {
  const Mlp net({3, 2}, Activation::kSigmoid);
  const std::string bytes = saved(net);
  ASSERT_GE(bytes.size(), 8u + 4 + 4 + 4 + 4 + 2 * 8);
  EXPECT_EQ(bytes.substr(0, 7), "DTECMLP");
  EXPECT_EQ(bytes.substr(8, 4), std::string("\x01\x00\x00\x00", 4));  // version
  EXPECT_EQ(bytes.substr(12, 4), std::string("\x04\x00\x00\x00", 4));  // float
  EXPECT_EQ(bytes.substr(16, 4), std::string("\x02\x00\x00\x00", 4));  // sigmoid
  EXPECT_EQ(bytes.substr(20, 4), std::string("\x02\x00\x00\x00", 4));  // two sizes
  EXPECT_EQ(bytes.substr(24, 8), std::string("\x03\0\0\0\0\0\0\0", 8));
  // header + 2×3 weights + 2 biases, 4 bytes each
  EXPECT_EQ(bytes.size(), 8u + 4 + 4 + 4 + 4 + 2 * 8 + 8 * 4);
}

/// Loading `bytes` into `net` throws std::runtime_error mentioning `part`,
/// and leaves `net` as it was.
void expect_load_fails(const std::string& bytes, Mlp& net, const std::string& part) {
  const Mlp before = net;
  std::istringstream in(bytes, std::ios::binary);
  try {
    load(in, net);
    ADD_FAILURE() << "load succeeded; expected an error about " << part;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
  for (std::size_t l = 0; l < net.num_layers(); ++l) {
    EXPECT_EQ(net.layers()[l].weight, before.layers()[l].weight);
  }
}

TEST(Serialize, MlpLoadValidatesShapes) {
  Rng rng(5);
  const Mlp net({4, 8, 2}, Activation::kTanh, rng);
  const std::string bytes = saved(net);
  Rng rng2(6);
  Mlp wider({4, 9, 2}, Activation::kTanh, rng2);
  expect_load_fails(bytes, wider, "layer sizes 4-8-2");
  Mlp deeper({4, 8, 8, 2}, Activation::kTanh);
  expect_load_fails(bytes, deeper, "layer sizes");
  Mlp other_activation({4, 8, 2}, Activation::kIdentity);
  expect_load_fails(bytes, other_activation, "output activation");
  Mlp target({4, 8, 2}, Activation::kTanh, rng2);
  expect_load_fails(bytes.substr(0, bytes.size() - 3), target, "truncated");
  expect_load_fails("not a net at all", target, "bad magic");
  expect_load_fails("", target, "truncated");
  std::string future = bytes;
  future[8] = 2;
  expect_load_fails(future, target, "version 2");
  std::ostringstream out(std::ios::binary);
  Rng rng3(5);
  save(out, MlpD({4, 8, 2}, Activation::kTanh, rng3));
  expect_load_fails(out.str(), target, "8-byte");
}

TEST(Serialize, AdamRoundTripContinuesIdentically) {
  Rng rng(31);
  Mlp net({3, 8, 2}, Activation::kIdentity, rng, MlpInit{std::nullopt});
  Adam adam(net, AdamConfig{.learning_rate = 1e-2});
  const Mlp::Matrix x = random_input(3, 16, 2);
  const Mlp::Matrix y = random_input(2, 16, 3);
  const Mlp::Vector w = Mlp::Vector::Ones(16);
  MlpWorkspace ws(net, 16);
  MlpGradients grads(net);
  Mlp::Matrix d;
  const auto train = [&](Mlp& n, Adam& a, int steps) {
    for (int i = 0; i < steps; ++i) {
      weighted_squared_error<float>(n.forward(x, ws), y, w, d);
      n.backward(ws, d, grads);
      a.step(n, grads);
    }
  };
  train(net, adam, 5);

  std::ostringstream net_out(std::ios::binary), adam_out(std::ios::binary);
  save(net_out, net);
  save(adam_out, adam);
  Mlp net2({3, 8, 2}, Activation::kIdentity);
  Adam adam2(net2, AdamConfig{.learning_rate = 1e-2});
  std::istringstream net_in(net_out.str(), std::ios::binary), adam_in(adam_out.str(), std::ios::binary);
  load(net_in, net2);
  load(adam_in, adam2);
  EXPECT_EQ(adam2.steps(), 5u);

  train(net, adam, 3);
  train(net2, adam2, 3);
  for (std::size_t l = 0; l < net.num_layers(); ++l) {
    EXPECT_EQ(net.layers()[l].weight, net2.layers()[l].weight);
    EXPECT_EQ(net.layers()[l].bias, net2.layers()[l].bias);
    EXPECT_EQ(adam.second_moment()[l].weight, adam2.second_moment()[l].weight);
  }
}

TEST(Serialize, AdamLoadValidatesShapes) {
  const Mlp net({3, 8, 2}, Activation::kIdentity);
  const Adam adam(net);
  std::ostringstream out(std::ios::binary);
  save(out, adam);
  const Mlp other({3, 7, 2}, Activation::kIdentity);
  Adam other_adam(other);
  std::istringstream in(out.str(), std::ios::binary);
  EXPECT_THROW(load(in, other_adam), std::runtime_error);
  EXPECT_EQ(other_adam.steps(), 0u);
  const Mlp shallow({3, 2}, Activation::kIdentity);
  Adam shallow_adam(shallow);
  std::istringstream in2(out.str(), std::ios::binary);
  EXPECT_THROW(load(in2, shallow_adam), std::runtime_error);
  std::istringstream in3(out.str().substr(0, out.str().size() - 1), std::ios::binary);
  Adam same(net);
  EXPECT_THROW(load(in3, same), std::runtime_error);
  std::istringstream in4(saved(net), std::ios::binary);  // a net is not Adam state
  EXPECT_THROW(load(in4, same), std::runtime_error);
}

}  // namespace
}  // namespace dtec::nn
