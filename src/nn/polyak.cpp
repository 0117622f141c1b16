#include "dtec/nn/polyak.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "internal.hpp"
#include "update_kernels.hpp"

namespace dtec::nn {

namespace {

template <typename Scalar>
void check_same_net(const BasicMlp<Scalar>& target, const BasicMlp<Scalar>& source,
                    const char* what) {
  if (target.layer_sizes() != source.layer_sizes() ||
      target.output_activation() != source.output_activation() ||
      !detail::same_shapes(target.layers(), source.layers())) {
    throw std::invalid_argument(std::string(what) + ": target " +
                                detail::sizes_string(target.layer_sizes()) + " " +
                                to_string(target.output_activation()) + " vs source " +
                                detail::sizes_string(source.layer_sizes()) + " " +
                                to_string(source.output_activation()));
  }
}

}  // namespace

template <typename Scalar>
void polyak_update(BasicMlp<Scalar>& target, const BasicMlp<Scalar>& source, double tau) {
  if (!(tau >= 0.0 && tau <= 1.0)) {
    throw std::invalid_argument("polyak_update: tau must be in [0, 1], got " + std::to_string(tau));
  }
  check_same_net(target, source, "polyak_update");
  // The end points are exact by definition: 0·θ' is not 0 when θ' is not
  // finite, and a copy need not round.
  if (tau == 0.0) return;
  if (tau == 1.0) {
    hard_update(target, source);
    return;
  }
  const detail::FlushDenormalsScope flush;
  // The kernel BasicMlp::backward_step fuses into its Adam pass: the same
  // bits either way.
  const detail::PolyakCoefficients<Scalar> c{static_cast<Scalar>(tau),
                                             static_cast<Scalar>(1.0 - tau)};
  for (std::size_t l = 0; l < target.num_layers(); ++l) {
    BasicDenseLayer<Scalar>& t = target.layer(l);
    const BasicDenseLayer<Scalar>& s = source.layers()[l];
    detail::polyak_kernel(t.weight.data(), s.weight.data(), t.weight.size(), c);
    detail::polyak_kernel(t.bias.data(), s.bias.data(), t.bias.size(), c);
  }
}

template <typename Scalar>
void hard_update(BasicMlp<Scalar>& target, const BasicMlp<Scalar>& source) {
  check_same_net(target, source, "hard_update");
  for (std::size_t l = 0; l < target.num_layers(); ++l) {
    target.layer(l).weight = source.layers()[l].weight;
    target.layer(l).bias = source.layers()[l].bias;
  }
}

template void polyak_update<float>(BasicMlp<float>&, const BasicMlp<float>&, double);
template void polyak_update<double>(BasicMlp<double>&, const BasicMlp<double>&, double);
template void hard_update<float>(BasicMlp<float>&, const BasicMlp<float>&);
template void hard_update<double>(BasicMlp<double>&, const BasicMlp<double>&);

}  // namespace dtec::nn
