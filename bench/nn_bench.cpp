/// Benchmarks of the nn module at the DDPG shapes: actor 57→256→256→256→16
/// (tanh), critic (57+16)→256→256→256→1, batch 64, one thread.
#include <benchmark/benchmark.h>

#include "dtec/nn/adam.hpp"
#include "dtec/nn/loss.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/nn/polyak.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {
namespace {

constexpr Eigen::Index kState = 57, kAction = 16, kBatch = 64;

Mlp::Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Mlp::Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.normal());
  return m;
}

/// Arg 0: actor, 1: critic.
Mlp make_net(int which, Rng& rng) {
  return which == 0 ? Mlp({kState, 256, 256, 256, kAction}, Activation::kTanh, rng)
                    : Mlp({kState + kAction, 256, 256, 256, 1}, Activation::kIdentity, rng);
}

void BM_Mlp_Forward(benchmark::State& state) {
  Rng rng(1);
  const Mlp net = make_net(static_cast<int>(state.range(0)), rng);
  MlpWorkspace ws(net, kBatch);
  const Mlp::Matrix x = random_matrix(net.input_size(), kBatch, rng);
  for (auto _ : state) benchmark::DoNotOptimize(net.forward(x, ws).data());
}
BENCHMARK(BM_Mlp_Forward)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Mlp_ForwardBackward(benchmark::State& state) {
  Rng rng(1);
  Mlp net = make_net(static_cast<int>(state.range(0)), rng);
  MlpWorkspace ws(net, kBatch);
  MlpGradients grads(net);
  Adam adam(net);
  const Mlp::Matrix x = random_matrix(net.input_size(), kBatch, rng);
  const Mlp::Matrix d_out = random_matrix(net.output_size(), kBatch, rng);
  for (auto _ : state) {
    net.forward(x, ws);
    net.backward(ws, d_out, grads);
    adam.step(net, grads);
    benchmark::DoNotOptimize(net.layers().back().bias.data());
  }
}
BENCHMARK(BM_Mlp_ForwardBackward)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Mlp_Infer(benchmark::State& state) {
  Rng rng(1);
  const Mlp net = make_net(0, rng);
  MlpWorkspace ws(net, 1);
  const Mlp::Vector x = random_matrix(kState, 1, rng);
  Mlp::Vector y(kAction);
  for (auto _ : state) {
    net.infer(x, y, ws);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_Mlp_Infer)->Unit(benchmark::kMicrosecond);

void BM_Adam_Step(benchmark::State& state) {
  Rng rng(1);
  Mlp net = make_net(0, rng);
  MlpGradients grads(net);
  for (auto& l : grads.layers) l.weight.setConstant(1e-3f);
  Adam adam(net);
  for (auto _ : state) adam.step(net, grads);
}
BENCHMARK(BM_Adam_Step)->Unit(benchmark::kMicrosecond);

void BM_Polyak_Update(benchmark::State& state) {
  Rng rng(1);
  const Mlp source = make_net(0, rng);
  Mlp target = make_net(0, rng);
  for (auto _ : state) polyak_update(target, source, 0.01);
}
BENCHMARK(BM_Polyak_Update)->Unit(benchmark::kMicrosecond);

/// One DDPG-shaped update: target actor and critic forward, critic
/// forward/backward/Adam, actor forward, critic forward and input backward,
/// actor backward/Adam, two soft updates.
void BM_Mlp_DdpgShapedUpdate(benchmark::State& state) {
  Rng rng(1);
  Mlp actor = make_net(0, rng), critic = make_net(1, rng);
  Mlp actor_target = actor, critic_target = critic;
  MlpWorkspace aws(actor, kBatch), cws(critic, kBatch), taws(actor, kBatch), tcws(critic, kBatch);
  MlpGradients ag(actor), cg(critic);
  Adam aadam(actor, AdamConfig{.learning_rate = 1e-4}), cadam(critic, AdamConfig{.learning_rate = 1e-3});
  const Mlp::Matrix s = random_matrix(kState, kBatch, rng), s2 = random_matrix(kState, kBatch, rng);
  const Mlp::Matrix a = random_matrix(kAction, kBatch, rng), y = random_matrix(1, kBatch, rng);
  const Mlp::Vector w = Mlp::Vector::Ones(kBatch);
  Mlp::Matrix cin(kState + kAction, kBatch), dq(1, kBatch), dcin(kState + kAction, kBatch);
  for (auto _ : state) {
    cin.topRows(kState) = s2;
    cin.bottomRows(kAction) = actor_target.forward(s2, taws);
    critic_target.forward(cin, tcws);
    cin.topRows(kState) = s;
    cin.bottomRows(kAction) = a;
    weighted_squared_error<float>(critic.forward(cin, cws), y, w, dq);
    critic.backward(cws, dq, cg);
    cadam.step(critic, cg);
    cin.bottomRows(kAction) = actor.forward(s, aws);
    critic.forward(cin, cws);
    dq.setConstant(-1.0f / kBatch);
    critic.backward_input(cws, dq, dcin);
    actor.backward(aws, dcin.bottomRows(kAction), ag);
    aadam.step(actor, ag);
    polyak_update(actor_target, actor, 0.01);
    polyak_update(critic_target, critic, 0.01);
  }
}
BENCHMARK(BM_Mlp_DdpgShapedUpdate)->Unit(benchmark::kMicrosecond);

/// The same update the way the agent runs it: backward, Adam and the soft
/// update fused per network (backward_step), ∂Q/∂a alone from the critic,
/// one workspace per network.
void BM_Mlp_DdpgShapedUpdateFused(benchmark::State& state) {
  Rng rng(1);
  Mlp actor = make_net(0, rng), critic = make_net(1, rng);
  Mlp actor_target = actor, critic_target = critic;
  MlpWorkspace aws(actor, kBatch), cws(critic, kBatch);
  MlpGradients ag(actor), cg(critic);
  Adam aadam(actor, AdamConfig{.learning_rate = 1e-4}), cadam(critic, AdamConfig{.learning_rate = 1e-3});
  const Mlp::Matrix s = random_matrix(kState, kBatch, rng), s2 = random_matrix(kState, kBatch, rng);
  const Mlp::Matrix a = random_matrix(kAction, kBatch, rng), y = random_matrix(1, kBatch, rng);
  const Mlp::Vector w = Mlp::Vector::Ones(kBatch);
  Mlp::Matrix cin(kState + kAction, kBatch), dq(1, kBatch), da(kAction, kBatch);
  for (auto _ : state) {
    cin.topRows(kState) = s2;
    cin.bottomRows(kAction) = actor_target.forward(s2, aws);
    critic_target.forward(cin, cws);
    cin.topRows(kState) = s;
    cin.bottomRows(kAction) = a;
    weighted_squared_error<float>(critic.forward(cin, cws), y, w, dq);
    critic.backward_step(cws, dq, cg, cadam, &critic_target, 0.01);
    cin.bottomRows(kAction) = actor.forward(s, aws);
    critic.forward(cin, cws);
    dq.setConstant(-1.0f / kBatch);
    critic.backward_input(cws, dq, da, kState);
    actor.backward_step(aws, da, ag, aadam, &actor_target, 0.01);
  }
}
BENCHMARK(BM_Mlp_DdpgShapedUpdateFused)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dtec::nn


