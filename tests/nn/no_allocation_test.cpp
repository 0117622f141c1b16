/// No heap allocation in a training step once its buffers exist.
///
/// Eigen allocates with std::malloc, not operator new, so counting operator
/// new alone would miss exactly the allocations that matter (a product that
/// needs a heap temporary). This binary therefore counts both, with
/// tests/support/counting_new.hpp (replacements of malloc and operator new
/// on glibc, the allocator's hooks under AddressSanitizer).
/// EIGEN_RUNTIME_NO_MALLOC is not used: its check sits in inline code
/// compiled into the library, and is an eigen_assert, which Release builds
/// compile out.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "../support/counting_new.hpp"
#include "dtec/nn/adam.hpp"
#include "dtec/nn/finite.hpp"
#include "dtec/nn/loss.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/nn/polyak.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {
namespace {

using AllocationCounter = test::CountAllocations;

void* volatile g_sink = nullptr;

TEST(NoAllocation, CounterSeesOperatorNewAndEigen) {
  const volatile int n = 100;
  {
    AllocationCounter counter;
    int* p = new int(n);
    g_sink = p;
    delete p;
    EXPECT_GE(counter.count(), 1);
  }
  static_assert(DTEC_TEST_COUNTS_MALLOC, "counting_new.hpp counts malloc in every build");
  {
    AllocationCounter counter;
    Eigen::MatrixXf m(n, n);
    g_sink = m.data();
    EXPECT_GE(counter.count(), 1) << "Eigen's malloc went uncounted";
  }
}

void fill(Mlp::Matrix& m, Rng& rng) {
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.normal());
}

/// The shapes of the target DDPG update: actor 57→256→256→256→16 (tanh),
/// critic (57+16)→256→256→256→1, batch 64, plus a half batch and a batch-1
/// action; every step after the first must not allocate.
TEST(NoAllocation, DdpgShapedStepAfterWarmUp) {
  constexpr Eigen::Index kState = 57, kAction = 16, kBatch = 64;
  Rng rng(1);
  Mlp actor({kState, 256, 256, 256, kAction}, Activation::kTanh, rng);
  Mlp critic({kState + kAction, 256, 256, 256, 1}, Activation::kIdentity, rng);
  Mlp actor_target = actor, critic_target = critic;
  MlpWorkspace actor_ws(actor, kBatch), critic_ws(critic, kBatch);
  MlpWorkspace target_actor_ws(actor, kBatch), target_critic_ws(critic, kBatch);
  MlpWorkspace act_ws(actor, 1);
  MlpGradients actor_grads(actor), critic_grads(critic);
  Adam actor_adam(actor, AdamConfig{.learning_rate = 1e-4});
  Adam critic_adam(critic, AdamConfig{.learning_rate = 1e-3, .max_grad_norm = 10.0});

  Mlp::Matrix states(kState, kBatch), next_states(kState, kBatch), actions(kAction, kBatch);
  Mlp::Matrix targets(1, kBatch);
  fill(states, rng);
  fill(next_states, rng);
  fill(actions, rng);
  fill(targets, rng);
  const Mlp::Vector weights = Mlp::Vector::Ones(kBatch);
  Mlp::Matrix critic_input(kState + kAction, kBatch);
  Mlp::Matrix d_q(1, kBatch), d_critic_input(kState + kAction, kBatch), d_actor_input(kState, kBatch);
  Mlp::Vector action(kAction);

  const auto step = [&](Eigen::Index n) {
    // target Q (the values are not used: only the passes matter here)
    critic_input.topRows(kState).leftCols(n) = next_states.leftCols(n);
    critic_input.bottomRows(kAction).leftCols(n) =
        actor_target.forward(next_states.leftCols(n), target_actor_ws);
    critic_target.forward(critic_input.leftCols(n), target_critic_ws);
    // critic update
    critic_input.topRows(kState).leftCols(n) = states.leftCols(n);
    critic_input.bottomRows(kAction).leftCols(n) = actions.leftCols(n);
    weighted_squared_error<float>(critic.forward(critic_input.leftCols(n), critic_ws),
                                  targets.leftCols(n), weights.head(n), d_q);
    critic.backward(critic_ws, d_q, critic_grads);
    critic_adam.step(critic, critic_grads);
    // actor update through the critic
    critic_input.bottomRows(kAction).leftCols(n) = actor.forward(states.leftCols(n), actor_ws);
    critic.forward(critic_input.leftCols(n), critic_ws);
    d_q.setConstant(-1.0f / static_cast<float>(n));
    critic.backward_input(critic_ws, d_q, d_critic_input);
    actor.backward(actor_ws, d_critic_input.bottomRows(kAction), actor_grads, &d_actor_input);
    actor_adam.step(actor, actor_grads);
    polyak_update(actor_target, actor, 0.01);
    polyak_update(critic_target, critic, 0.01);
    actor.infer(states.col(0), action, act_ws);
    return all_finite(actor) && all_finite(critic) && all_finite(critic_grads);
  };

  ASSERT_TRUE(step(kBatch));  // warm-up: sizes d_q, d_critic_input, d_actor_input, product scratch
  long full = 0;
  {
    AllocationCounter counter;
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(step(kBatch));
    full = counter.count();
  }
  EXPECT_EQ(full, 0) << "allocations in three batch-64 steps";

  d_q.resize(1, 32);  // a smaller batch sizes its own outputs once
  d_critic_input.resize(kState + kAction, 32);
  d_actor_input.resize(kState, 32);
  {
    AllocationCounter counter;
    EXPECT_TRUE(step(32));
    EXPECT_EQ(counter.count(), 0) << "allocations in a batch-32 step";
  }
  {
    AllocationCounter counter;
    hard_update(actor_target, actor);
    EXPECT_EQ(counter.count(), 0) << "allocations in hard_update";
  }
}

/// The agent's path: backward_step (backward, Adam and the soft update fused,
/// gradients in the workspace's layer buffer) and ∂Q/∂a alone from
/// backward_input.
TEST(NoAllocation, FusedStepAfterWarmUp) {
  constexpr Eigen::Index kState = 57, kAction = 16, kBatch = 64;
  Rng rng(2);
  Mlp actor({kState, 256, 256, 256, kAction}, Activation::kTanh, rng);
  Mlp critic({kState + kAction, 256, 256, 256, 1}, Activation::kIdentity, rng);
  Mlp actor_target = actor, critic_target = critic;
  MlpWorkspace actor_ws(actor, kBatch), critic_ws(critic, kBatch);
  MlpGradients actor_grads(actor), critic_grads(critic);
  Adam actor_adam(actor, AdamConfig{.learning_rate = 1e-4});
  Adam critic_adam(critic, AdamConfig{.learning_rate = 1e-3});
  Mlp::Matrix input(kState + kAction, kBatch), states(kState, kBatch);
  fill(input, rng);
  fill(states, rng);
  Mlp::Matrix d_q = Mlp::Matrix::Constant(1, kBatch, 0.01f), d_action(kAction, kBatch);
  const auto step = [&] {
    critic.forward(input, critic_ws);
    critic.backward_step(critic_ws, d_q, critic_grads, critic_adam, &critic_target, 0.01);
    input.bottomRows(kAction) = actor.forward(states, actor_ws);
    critic.forward(input, critic_ws);
    critic.backward_input(critic_ws, d_q, d_action, kState);
    actor.backward_step(actor_ws, d_action, actor_grads, actor_adam, &actor_target, 0.01);
    return all_finite(actor) && all_finite(critic);
  };
  ASSERT_TRUE(step());  // warm-up: the workspaces' gradient and product scratch
  AllocationCounter counter;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(step());
  EXPECT_EQ(counter.count(), 0) << "allocations in three fused steps";
}

}  // namespace
}  // namespace dtec::nn
