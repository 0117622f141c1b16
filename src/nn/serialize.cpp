#include "dtec/nn/serialize.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dtec/util/archive.hpp"
#include "internal.hpp"

namespace dtec::nn {

namespace {

constexpr std::array<char, 8> kMlpMagic{'D', 'T', 'E', 'C', 'M', 'L', 'P', '\0'};
constexpr std::array<char, 8> kAdamMagic{'D', 'T', 'E', 'C', 'A', 'D', 'A', 'M'};
constexpr std::uint32_t kVersion = 1;

/// Magic, version and scalar size.
template <class A>
void visit_header(A& a, const std::string& name, const std::array<char, 8>& magic,
                  std::uint32_t scalar_bytes, const char* kind) {
  a.expect(name + " magic", magic, [&](const auto&) {
    return fmt::format("{}: not {} (bad magic)", name, kind);
  });
  a.expect(name + " format version", kVersion, [&](std::uint32_t got) {
    return fmt::format("{}: format version {}, expected {}", name, got, kVersion);
  });
  a.expect(name + " scalar size", scalar_bytes, [&](std::uint32_t got) {
    return fmt::format("{}: saved with {}-byte scalars, loading into {}-byte", name, got,
                       scalar_bytes);
  });
}

/// W (column-major), then b.
template <class A, class Layer>
void visit_layer(A& a, const std::string& what, Layer& layer) {
  a.items(what, std::span(layer.weight.data(), static_cast<std::size_t>(layer.weight.size())));
  a.items(what, std::span(layer.bias.data(), static_cast<std::size_t>(layer.bias.size())));
}

}  // namespace

template <class A, class Net>
  requires detail::kIsMlp<std::remove_const_t<Net>>
void visit_state(A& a, std::string_view name_view, Net& net) {
  using Layer = typename std::remove_const_t<Net>::Layer;
  using Scalar = typename decltype(Layer::weight)::Scalar;
  const std::string name(name_view);
  visit_header(a, name, kMlpMagic, sizeof(Scalar), "a net");
  const Activation activation = net.output_activation();
  a.expect(name + " output activation", static_cast<std::uint32_t>(activation),
           [&](std::uint32_t got) {
             return fmt::format("{}: output activation {} in stream, net has {} ({})", name, got,
                                static_cast<std::uint32_t>(activation), to_string(activation));
           });
  const std::vector<Eigen::Index>& sizes = net.layer_sizes();
  a.expect(name + " layer count", static_cast<std::uint32_t>(sizes.size()),
           [&](std::uint32_t got) {
             return fmt::format("{}: {} layer sizes in stream, net has {}", name, got,
                                detail::sizes_string(sizes));
           });
  std::vector<std::uint64_t> stream_sizes(sizes.begin(), sizes.end());
  a.items(name + " layer sizes", std::span(stream_sizes));
  const std::string parameters = name + " parameters";
  if constexpr (A::kReading) {
    const std::vector<Eigen::Index> got(stream_sizes.begin(), stream_sizes.end());
    if (got != sizes) {
      a.fail(fmt::format("{}: layer sizes {} in stream, net has {}", name,
                         detail::sizes_string(got), detail::sizes_string(sizes)));
    }
    // Read into a copy and commit only when all of it arrived.
    std::vector<Layer> layers = net.layers();
    for (Layer& layer : layers) visit_layer(a, parameters, layer);
    for (std::size_t l = 0; l < layers.size(); ++l) {
      net.layer(l).weight.swap(layers[l].weight);
      net.layer(l).bias.swap(layers[l].bias);
    }
  } else {
    for (const Layer& layer : net.layers()) visit_layer(a, parameters, layer);
  }
}

template <class A, class Optimizer>
  requires detail::kIsAdam<std::remove_const_t<Optimizer>>
void visit_state(A& a, std::string_view name_view, Optimizer& adam) {
  using Layer = typename std::remove_const_t<Optimizer>::Layer;
  using Scalar = typename decltype(Layer::weight)::Scalar;
  const std::string name(name_view);
  visit_header(a, name, kAdamMagic, sizeof(Scalar), "Adam state");
  const std::vector<Layer>& m = adam.first_moment();
  a.expect(name + " layer count", static_cast<std::uint32_t>(m.size()), [&](std::uint32_t got) {
    return fmt::format("{}: {} layers in stream, optimiser has {} ({})", name, got, m.size(),
                       detail::shapes_string(m));
  });
  for (std::size_t l = 0; l < m.size(); ++l) {
    const std::array<std::uint64_t, 2> shape{static_cast<std::uint64_t>(m[l].weight.rows()),
                                             static_cast<std::uint64_t>(m[l].weight.cols())};
    a.expect(name + " layer shape", shape, [&](const std::array<std::uint64_t, 2>& got) {
      return fmt::format("{}: layer {} is {} x {} in stream, optimiser has {} x {}", name, l,
                         got[0], got[1], shape[0], shape[1]);
    });
  }
  std::uint64_t steps = adam.steps();
  a.field(name + " step count", steps);
  const std::string moments = name + " moments";
  if constexpr (A::kReading) {
    std::vector<Layer> first = m, second = adam.second_moment();
    for (Layer& layer : first) visit_layer(a, moments, layer);
    for (Layer& layer : second) visit_layer(a, moments, layer);
    adam.set_state(steps, std::move(first), std::move(second));
  } else {
    for (const Layer& layer : m) visit_layer(a, moments, layer);
    for (const Layer& layer : adam.second_moment()) visit_layer(a, moments, layer);
  }
}

template <typename Scalar>
void save(std::ostream& out, const BasicMlp<Scalar>& net) {
  bin::ArchiveWriter archive(out, "mlp save");
  visit_state(archive, "net", net);
}

template <typename Scalar>
void load(std::istream& in, BasicMlp<Scalar>& net) {
  bin::ArchiveReader archive(in, "mlp load");
  visit_state(archive, "net", net);
}

template <typename Scalar>
void save(std::ostream& out, const BasicAdam<Scalar>& adam) {
  bin::ArchiveWriter archive(out, "adam save");
  visit_state(archive, "adam", adam);
}

template <typename Scalar>
void load(std::istream& in, BasicAdam<Scalar>& adam) {
  bin::ArchiveReader archive(in, "adam load");
  visit_state(archive, "adam", adam);
}

#define DTEC_NN_SERIALIZE(Scalar)                                                              \
  template void visit_state(bin::ArchiveWriter&, std::string_view, const BasicMlp<Scalar>&);   \
  template void visit_state(bin::ArchiveReader&, std::string_view, BasicMlp<Scalar>&);         \
  template void visit_state(bin::ArchiveWriter&, std::string_view, const BasicAdam<Scalar>&);  \
  template void visit_state(bin::ArchiveReader&, std::string_view, BasicAdam<Scalar>&);        \
  template void save<Scalar>(std::ostream&, const BasicMlp<Scalar>&);                          \
  template void load<Scalar>(std::istream&, BasicMlp<Scalar>&);                                \
  template void save<Scalar>(std::ostream&, const BasicAdam<Scalar>&);                         \
  template void load<Scalar>(std::istream&, BasicAdam<Scalar>&);
DTEC_NN_SERIALIZE(float)
DTEC_NN_SERIALIZE(double)
#undef DTEC_NN_SERIALIZE

}  // namespace dtec::nn
