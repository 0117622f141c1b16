// The run-time choice of the product kernels (dtec/nn/kernels.hpp): every
// path this CPU supports is forced in turn, and
//  - the AVX2 and the AVX-512 kernels give the same bits (every product
//    form, every shape of gemm_test, and a full DDPG-shaped update: forward,
//    backward, Adam and the soft target update);
//  - the generic path (Eigen's GEMM) agrees with them to rounding: products
//    within 4(k + 1)·ε of a double-precision reference (as gemm_test), the
//    gradients of a backward pass within 1e-4 of the layer's largest
//    gradient, and after three Adam steps every parameter within 1e-6 +
//    1e-4·|θ| except where Adam's normalised step amplifies a rounding
//    difference of a near-zero gradient (at most 0.1% of them, and even those
//    within Adam's bound of 2·lr per step);
//  - Adam and the soft update give the same bits on the AVX-512 and AVX2
//    paths, and agree to rounding with the generic one;
//  - a path the CPU lacks, or a name that is none, is refused, by
//    set_kernel_path and by DTEC_KERNELS alike (KernelPathError, also on
//    the first kernel_path() where no front end checked the variable).
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "../../src/nn/gemm.hpp"
#include "../support/run_command.hpp"
#include "dtec/nn/adam.hpp"
#include "dtec/nn/kernels.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/nn/polyak.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {
namespace {

using detail::Op;
using Index = Eigen::Index;

/// Restores the path chosen at start-up when a test ends.
class KernelPaths : public ::testing::Test {
protected:
  KernelPaths() : saved_(kernel_path()) {}
  ~KernelPaths() override { set_kernel_path(saved_); }

  static std::vector<KernelPath> supported() {
    std::vector<KernelPath> paths;
    for (KernelPath p : {KernelPath::kAvx512, KernelPath::kAvx2, KernelPath::kGeneric}) {
      if (cpu_supports(p)) paths.push_back(p);
    }
    return paths;
  }

private:
  KernelPath saved_;
};

MatrixX<float> random_matrix(Index rows, Index cols, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixX<float> m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(u(rng));
  return m;
}

bool same_bits(const MatrixX<float>& a, const MatrixX<float>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<std::size_t>(a.size())) == 0;
}

double tolerance(Index k) {
  return 4.0 * static_cast<double>(k + 1) * static_cast<double>(std::numeric_limits<float>::epsilon());
}

const std::vector<std::tuple<Index, Index, Index>> kShapes = {
    {256, 64, 256}, {256, 64, 57}, {256, 64, 73}, {16, 64, 256}, {256, 256, 64}, {16, 256, 64},
    {57, 64, 256},  {16, 64, 73},  {1, 64, 256},  {256, 1, 64},  {47, 49, 31},  {15, 50, 17},
    {16, 48, 5},    {3, 4, 5},     {130, 97, 300}, {33, 7, 1},   {64, 16, 256}, {17, 200, 64},
    {9, 48, 12},    {23, 61, 40}};

/// Every product form of one shape on the current path: add (4 layouts),
/// assign (2), dense forward with and without ReLU, the masked backward δ.
std::vector<MatrixX<float>> all_products(Index m, Index n, Index k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ProductWorkspace ws;
  std::vector<MatrixX<float>> out;
  const MatrixX<float> c0 = random_matrix(m, n, rng);
  for (const Op op_a : {Op::kPlain, Op::kTransposed}) {
    for (const Op op_b : {Op::kPlain, Op::kTransposed}) {
      const MatrixX<float> a = op_a == Op::kPlain ? random_matrix(m, k, rng) : random_matrix(k, m, rng);
      const MatrixX<float> b = op_b == Op::kPlain ? random_matrix(k, n, rng) : random_matrix(n, k, rng);
      MatrixX<float> c = c0;
      detail::add_product<float>(ws, c, a, op_a, b, op_b);
      out.push_back(c);
      if (op_a != op_b) {
        MatrixX<float> d = MatrixX<float>::Constant(m, n, std::numeric_limits<float>::quiet_NaN());
        detail::assign_product<float>(ws, d, a, op_a, b, op_b);
        out.push_back(d);
      }
    }
  }
  const MatrixX<float> w = random_matrix(m, k, rng), x = random_matrix(k, n, rng);
  const VectorX<float> bias = random_matrix(m, 1, rng);
  for (const bool relu : {false, true}) {
    MatrixX<float> z(m, n);
    detail::dense_forward(ws, z, w, x, bias, relu);
    out.push_back(z);
  }
  const MatrixX<float> wt = random_matrix(k, m, rng), delta = random_matrix(k, n, rng);
  const MatrixX<float> y = random_matrix(m, n, rng);
  MatrixX<float> d(m, n);
  detail::backward_delta_relu(ws, d, wt, delta, y);
  out.push_back(d);
  return out;
}

TEST_F(KernelPaths, NamesRoundTripAndGenericAlwaysRuns) {
  for (KernelPath p : {KernelPath::kAvx512, KernelPath::kAvx2, KernelPath::kGeneric}) {
    EXPECT_EQ(parse_kernel_path(to_string(p)), p);
  }
  EXPECT_EQ(parse_kernel_path("AVX2"), std::nullopt);
  EXPECT_TRUE(cpu_supports(KernelPath::kGeneric));
  EXPECT_TRUE(cpu_supports(best_kernel_path()));
  // The fastest supported path is the default where DTEC_KERNELS is unset.
  if (cpu_supports(KernelPath::kAvx512)) {
    EXPECT_EQ(best_kernel_path(), KernelPath::kAvx512);
    EXPECT_TRUE(cpu_supports(KernelPath::kAvx2));  // x86-64-v4 includes v3
  }
}

TEST_F(KernelPaths, ForcingSetsThePathAndRefusesWhatTheCpuLacks) {
  for (KernelPath p : {KernelPath::kAvx512, KernelPath::kAvx2, KernelPath::kGeneric}) {
    const KernelPath before = kernel_path();
    if (cpu_supports(p)) {
      set_kernel_path(p);
      EXPECT_EQ(kernel_path(), p);
      EXPECT_EQ(product_kernels(), p == KernelPath::kAvx512 ? "dtec-avx512"
                                   : p == KernelPath::kAvx2 ? "dtec-avx2"
                                                            : "eigen");
    } else {
      EXPECT_THROW(set_kernel_path(p), KernelPathError) << to_string(p);
      EXPECT_EQ(kernel_path(), before) << "a refused path changes nothing";
    }
  }
  EXPECT_THROW(set_kernel_path(std::string_view("avx1024")), KernelPathError);
  set_kernel_path(std::string_view("generic"));
  EXPECT_EQ(kernel_path(), KernelPath::kGeneric);
}

/// Runs `body` with DTEC_KERNELS=value, then unsets it again.
template <class F>
void with_dtec_kernels(const char* value, F body) {
  ::setenv("DTEC_KERNELS", value, 1);
  body();
  ::unsetenv("DTEC_KERNELS");
}

std::string kernel_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const KernelPathError& e) {
    return e.what();
  }
  return "(no KernelPathError)";
}

TEST_F(KernelPaths, DtecKernelsIsCheckedWithOneMessage) {
  with_dtec_kernels("avx1024", [] {
    EXPECT_EQ(kernel_error([] { init_kernel_path_from_environment(); }),
              "DTEC_KERNELS: unknown kernel path \"avx1024\"; expected avx512, avx2 or generic");
  });
  for (KernelPath p : {KernelPath::kAvx512, KernelPath::kAvx2}) {
    if (cpu_supports(p)) continue;
    with_dtec_kernels(std::string(to_string(p)).c_str(), [p] {
      const std::string m = kernel_error([] { init_kernel_path_from_environment(); });
      EXPECT_EQ(m.rfind("DTEC_KERNELS: this CPU cannot run the " + std::string(to_string(p)) +
                            " kernels (it runs: ",
                        0),
                0u)
          << m;
      // The same words as forcing it in code, after what asked.
      const std::string forced = kernel_error([p] { set_kernel_path(p); });
      EXPECT_EQ(m.substr(m.find(':')), forced.substr(forced.find(':')));
    });
  }
}

// Without a front end's check first, kernel_path() throws on a bad
// DTEC_KERNELS (it used to end the process): run in a fresh process, where
// no path is chosen yet; the test runs itself as that process.
TEST(KernelChoice, ABadDtecKernelsThrowsFromTheFirstKernelPath) {
  if (std::getenv("DTEC_KERNEL_CHOICE_CHILD") != nullptr) {
    for (int i = 0; i < 2; ++i) {  // refused again: nothing was chosen
      EXPECT_EQ(kernel_error([] { kernel_path(); }),
                "DTEC_KERNELS: unknown kernel path \"avx1024\"; expected avx512, avx2 or "
                "generic");
    }
    ::unsetenv("DTEC_KERNELS");
    EXPECT_EQ(kernel_path(), best_kernel_path());
    return;
  }
  std::array<char, 4096> self{};
  const ssize_t n = ::readlink("/proc/self/exe", self.data(), self.size() - 1);
  ASSERT_GT(n, 0);
  const auto r = test::run_command(
      "DTEC_KERNEL_CHOICE_CHILD=1 DTEC_KERNELS=avx1024 '" + std::string(self.data()) +
      "' --gtest_filter=KernelChoice.ABadDtecKernelsThrowsFromTheFirstKernelPath");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[  PASSED  ] 1 test"), std::string::npos) << r.output;
}

TEST_F(KernelPaths, ProductsOfEveryPathAgree) {
  for (const auto& [m, n, k] : kShapes) {
    const std::uint64_t seed = static_cast<std::uint64_t>(m * 1000003 + n * 1009 + k);
    set_kernel_path(KernelPath::kGeneric);
    const std::vector<MatrixX<float>> generic = all_products(m, n, k, seed);
    std::optional<std::vector<MatrixX<float>>> first_kernels;
    for (KernelPath p : supported()) {
      if (p == KernelPath::kGeneric) continue;
      set_kernel_path(p);
      const std::vector<MatrixX<float>> got = all_products(m, n, k, seed);
      ASSERT_EQ(got.size(), generic.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        // Magnitudes up to k + 1 (c0 or the bias, plus k terms in [−1, 1]).
        const double err = (got[i].cast<double>() - generic[i].cast<double>()).cwiseAbs().maxCoeff();
        EXPECT_LE(err, 2 * tolerance(k)) << to_string(p) << " vs generic, " << m << "x" << n
                                         << "x" << k << " form " << i;
      }
      if (!first_kernels) {
        first_kernels = got;
      } else {
        // The AVX-512 and the AVX2 kernels: the same bits.
        for (std::size_t i = 0; i < got.size(); ++i) {
          EXPECT_TRUE(same_bits(got[i], (*first_kernels)[i]))
              << to_string(p) << " vs avx512, " << m << "x" << n << "x" << k << " form " << i;
        }
      }
    }
  }
}

struct Trained {
  std::vector<Mlp::Layer> params, target, grads;
  Mlp::Matrix d_input;
};

/// Three DDPG-shaped steps (the actor, batch 64: forward, backward_step with
/// Adam and the soft target update) from the same start, and one plain
/// backward's gradients, on the current path.
Trained train() {
  Rng rng(21);
  Mlp net({57, 256, 256, 256, 16}, Activation::kTanh, rng);
  Mlp target = net;
  Adam adam(net, AdamConfig{.learning_rate = 1e-3});
  MlpWorkspace ws(net, 64);
  MlpGradients grads(net);
  Trained t;
  for (int step = 0; step < 3; ++step) {
    Mlp::Matrix x(57, 64), d_out(16, 64);
    for (Index i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
    for (Index i = 0; i < d_out.size(); ++i) d_out.data()[i] = static_cast<float>(rng.normal());
    net.forward(x, ws);
    if (step == 2) {
      net.backward(ws, d_out, grads, &t.d_input);
      t.grads = grads.layers;
    }
    net.backward_step(ws, d_out, grads, adam, &target, 0.01);
  }
  t.params = net.layers();
  t.target = target.layers();
  return t;
}

TEST_F(KernelPaths, FullUpdateOfEveryPathAgrees) {
  set_kernel_path(KernelPath::kGeneric);
  const Trained generic = train();
  std::optional<Trained> first_kernels;
  for (KernelPath p : supported()) {
    if (p == KernelPath::kGeneric) continue;
    set_kernel_path(p);
    const Trained got = train();
    for (std::size_t l = 0; l < got.grads.size(); ++l) {
      const double scale = generic.grads[l].weight.cwiseAbs().maxCoeff();
      EXPECT_LE((got.grads[l].weight - generic.grads[l].weight).cwiseAbs().maxCoeff(), 1e-4 * scale)
          << to_string(p) << " gradient, layer " << l;
    }
    const double lr = 1e-3, steps = 3;
    for (auto which : {&Trained::params, &Trained::target}) {
      Index loose = 0, total = 0;
      for (std::size_t l = 0; l < got.params.size(); ++l) {
        const auto& a = (got.*which)[l].weight;
        const auto& b = (generic.*which)[l].weight;
        const Eigen::ArrayXXf diff = (a - b).array().abs();
        EXPECT_LE(diff.maxCoeff(), 2 * lr * steps + 1e-6) << to_string(p) << " layer " << l;
        loose += (diff > 1e-6f + 1e-4f * b.array().abs()).count();
        total += a.size();
      }
      EXPECT_LE(loose, total / 1000) << to_string(p) << ": " << loose << " of " << total;
    }
    if (!first_kernels) {
      first_kernels = got;
      continue;
    }
    // The AVX-512 and the AVX2 kernels: the same bits, all the way.
    for (std::size_t l = 0; l < got.params.size(); ++l) {
      EXPECT_TRUE(same_bits(got.params[l].weight, first_kernels->params[l].weight)) << l;
      EXPECT_EQ(got.params[l].bias, first_kernels->params[l].bias) << l;
      EXPECT_TRUE(same_bits(got.target[l].weight, first_kernels->target[l].weight)) << l;
      EXPECT_TRUE(same_bits(got.grads[l].weight, first_kernels->grads[l].weight)) << l;
    }
    EXPECT_TRUE(same_bits(got.d_input, first_kernels->d_input));
  }
}

/// Two Adam steps and a soft update of a net whose every array ends in a
/// partial vector (sizes not multiples of 8), on the current path, from
/// fixed gradients: only the element-wise kernels differ between paths.
std::vector<Mlp::Layer> adam_and_polyak() {
  Rng rng(5);
  Mlp net({13, 37, 5}, Activation::kTanh, rng);
  Mlp target = net;
  Adam adam(net, AdamConfig{.learning_rate = 1e-2});
  MlpGradients grads(net);
  for (int step = 0; step < 2; ++step) {
    for (auto& layer : grads.layers) {
      for (Index i = 0; i < layer.weight.size(); ++i) layer.weight.data()[i] = static_cast<float>(rng.normal());
      for (Index i = 0; i < layer.bias.size(); ++i) layer.bias.data()[i] = static_cast<float>(rng.normal());
    }
    adam.step(net, grads);
  }
  polyak_update(target, net, 0.3);
  std::vector<Mlp::Layer> out = net.layers();
  out.insert(out.end(), target.layers().begin(), target.layers().end());
  return out;
}

TEST_F(KernelPaths, AdamAndSoftUpdateOfEveryPathAgree) {
  // The kernel paths: the same bits (IEEE square root and division, fused
  // multiply-adds, masked tails). The generic path's Eigen loop takes Eigen's
  // fast square root (an rsqrt estimate and one Newton step), so it agrees
  // to rounding only.
  set_kernel_path(KernelPath::kGeneric);
  const std::vector<Mlp::Layer> generic = adam_and_polyak();
  std::optional<std::vector<Mlp::Layer>> first;
  for (KernelPath p : supported()) {
    if (p == KernelPath::kGeneric) continue;
    set_kernel_path(p);
    const std::vector<Mlp::Layer> got = adam_and_polyak();
    for (std::size_t l = 0; l < got.size(); ++l) {
      EXPECT_LE((got[l].weight - generic[l].weight).cwiseAbs().maxCoeff(), 1e-6)
          << to_string(p) << " array " << l;
      EXPECT_LE((got[l].bias - generic[l].bias).cwiseAbs().maxCoeff(), 1e-6)
          << to_string(p) << " array " << l;
    }
    if (!first) {
      first = got;
      continue;
    }
    for (std::size_t l = 0; l < got.size(); ++l) {
      EXPECT_TRUE(same_bits(got[l].weight, (*first)[l].weight)) << to_string(p) << " array " << l;
      EXPECT_EQ(std::memcmp(got[l].bias.data(), (*first)[l].bias.data(),
                            sizeof(float) * static_cast<std::size_t>(got[l].bias.size())),
                0)
          << to_string(p) << " array " << l;
    }
  }
}

TEST_F(KernelPaths, FmaPeakIsPositiveWhereTheCpuHasTheWidth) {
  for (KernelPath p : {KernelPath::kAvx512, KernelPath::kAvx2}) {
    if (cpu_supports(p)) {
      EXPECT_GT(fma_peak_gflops(p, 0.01, 1), 0.0) << to_string(p);
    } else {
      EXPECT_THROW(fma_peak_gflops(p, 0.01, 1), std::invalid_argument) << to_string(p);
    }
  }
}

}  // namespace
}  // namespace dtec::nn
