#include "dtec/nn/adam.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "internal.hpp"

namespace dtec::nn {

void AdamConfig::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("adam: " + what); };
  if (!(std::isfinite(learning_rate) && learning_rate > 0.0)) fail("learning_rate must be > 0");
  if (!(beta1 >= 0.0 && beta1 < 1.0)) fail("beta1 must be in [0, 1)");
  if (!(beta2 >= 0.0 && beta2 < 1.0)) fail("beta2 must be in [0, 1)");
  if (!(std::isfinite(epsilon) && epsilon > 0.0)) fail("epsilon must be > 0");
  if (!(std::isfinite(max_grad_norm) && max_grad_norm >= 0.0)) fail("max_grad_norm must be >= 0");
}

namespace {

/// Coefficients of one step, computed once in double.
struct StepCoefficients {
  double beta1, beta2;
  double g1;            ///< (1 − β₁)·s, s the clipping scale
  double g2;            ///< (1 − β₂)·s²
  double step_size;     ///< α / (1 − β₁ᵗ)
  double inv_sqrt_bc2;  ///< 1 / √(1 − β₂ᵗ)
  double epsilon;
};

/// The update of one tensor: three Eigen array passes, each vectorised and
/// none allocating. (Chunking them for L1 locality measured no faster: the
/// step is bound by the vector sqrt and divide, not by memory.)
template <typename Scalar>
void update_tensor(Scalar* theta, const Scalar* g, Scalar* m, Scalar* v, Eigen::Index size,
                   const StepCoefficients& c) {
  using Array = Eigen::Array<Scalar, Eigen::Dynamic, 1>;
  Eigen::Map<Array> th(theta, size);
  Eigen::Map<const Array> gr(g, size);
  Eigen::Map<Array> mm(m, size);
  Eigen::Map<Array> vv(v, size);
  mm = Scalar(c.beta1) * mm + Scalar(c.g1) * gr;
  vv = Scalar(c.beta2) * vv + Scalar(c.g2) * gr.square();
  th -= Scalar(c.step_size) * mm / (vv.sqrt() * Scalar(c.inv_sqrt_bc2) + Scalar(c.epsilon));
}

}  // namespace

template <typename Scalar>
BasicAdam<Scalar>::BasicAdam(const BasicMlp<Scalar>& net, const AdamConfig& config)
    : config_(config) {
  config_.validate();
  m_.reserve(net.num_layers());
  v_.reserve(net.num_layers());
  for (const auto& layer : net.layers()) {
    Layer zero{MatrixX<Scalar>::Zero(layer.weight.rows(), layer.weight.cols()),
               VectorX<Scalar>::Zero(layer.bias.size())};
    m_.push_back(zero);
    v_.push_back(std::move(zero));
  }
}

template <typename Scalar>
void BasicAdam<Scalar>::set_learning_rate(double learning_rate) {
  AdamConfig c = config_;
  c.learning_rate = learning_rate;
  c.validate();
  config_ = c;
}

template <typename Scalar>
void BasicAdam<Scalar>::step(BasicMlp<Scalar>& net, const BasicMlpGradients<Scalar>& grads) {
  if (!detail::same_shapes(net.layers(), m_) || !detail::same_shapes(grads.layers, m_)) {
    throw std::invalid_argument("adam step: net " + detail::shapes_string(net.layers()) +
                                " / gradients " + detail::shapes_string(grads.layers) +
                                " do not match the optimiser's " + detail::shapes_string(m_));
  }
  const detail::FlushDenormalsScope flush;
  double scale = 1.0;
  if (config_.max_grad_norm > 0.0) {
    const double norm = global_norm(grads);
    // A non-finite norm makes the scale NaN and the update NaN: the trainer's
    // all_finite check then stops, rather than a silent skip.
    if (!(norm <= config_.max_grad_norm)) scale = config_.max_grad_norm / norm;
  }
  ++t_;
  const double t = static_cast<double>(t_);
  const StepCoefficients c{
      config_.beta1,
      config_.beta2,
      (1.0 - config_.beta1) * scale,
      (1.0 - config_.beta2) * scale * scale,
      config_.learning_rate / (1.0 - std::pow(config_.beta1, t)),
      1.0 / std::sqrt(1.0 - std::pow(config_.beta2, t)),
      config_.epsilon,
  };
  for (std::size_t l = 0; l < m_.size(); ++l) {
    Layer& p = net.layer(l);
    const Layer& g = grads.layers[l];
    update_tensor(p.weight.data(), g.weight.data(), m_[l].weight.data(), v_[l].weight.data(),
                  p.weight.size(), c);
    update_tensor(p.bias.data(), g.bias.data(), m_[l].bias.data(), v_[l].bias.data(),
                  p.bias.size(), c);
  }
}

template <typename Scalar>
void BasicAdam<Scalar>::set_state(std::uint64_t steps, std::vector<Layer> first_moment,
                                  std::vector<Layer> second_moment) {
  if (!detail::same_shapes(first_moment, m_) || !detail::same_shapes(second_moment, v_)) {
    throw std::invalid_argument("adam set_state: moments " + detail::shapes_string(first_moment) +
                                " / " + detail::shapes_string(second_moment) +
                                " do not match the optimiser's " + detail::shapes_string(m_));
  }
  t_ = steps;
  m_ = std::move(first_moment);
  v_ = std::move(second_moment);
}

template class BasicAdam<float>;
template class BasicAdam<double>;

}  // namespace dtec::nn
