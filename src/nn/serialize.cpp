#include "dtec/nn/serialize.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "internal.hpp"

namespace dtec::nn {

namespace {

constexpr std::array<char, 8> kMlpMagic{'D', 'T', 'E', 'C', 'M', 'L', 'P', '\0'};
constexpr std::array<char, 8> kAdamMagic{'D', 'T', 'E', 'C', 'A', 'D', 'A', 'M'};
constexpr std::uint32_t kVersion = 1;

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

void write_bytes(std::ostream& out, const void* data, std::size_t size) {
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

void read_bytes(std::istream& in, void* data, std::size_t size, const char* what) {
  in.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) fail(std::string(what) + ": stream truncated");
}

/// Unsigned integer, least significant byte first.
template <typename U>
void write_uint(std::ostream& out, U value) {
  static_assert(std::is_unsigned_v<U>);
  std::array<unsigned char, sizeof(U)> bytes{};
  for (std::size_t i = 0; i < sizeof(U); ++i) bytes[i] = static_cast<unsigned char>(value >> (8 * i));
  write_bytes(out, bytes.data(), bytes.size());
}

template <typename U>
U read_uint(std::istream& in, const char* what) {
  static_assert(std::is_unsigned_v<U>);
  std::array<unsigned char, sizeof(U)> bytes{};
  read_bytes(in, bytes.data(), bytes.size(), what);
  U value = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) value |= static_cast<U>(static_cast<U>(bytes[i]) << (8 * i));
  return value;
}

/// Same-size unsigned type for a scalar's bit pattern.
template <typename Scalar>
using Bits = std::conditional_t<sizeof(Scalar) == 4, std::uint32_t, std::uint64_t>;

/// IEEE scalars, little-endian. On little-endian hosts (all we build for)
/// that is the memory image, written in one call; elsewhere byte by byte.
template <typename Scalar>
void write_scalars(std::ostream& out, const Scalar* data, Eigen::Index count) {
  static_assert(sizeof(Scalar) == sizeof(Bits<Scalar>));
  if constexpr (std::endian::native == std::endian::little) {
    write_bytes(out, data, sizeof(Scalar) * static_cast<std::size_t>(count));
  } else {
    for (Eigen::Index i = 0; i < count; ++i) write_uint(out, std::bit_cast<Bits<Scalar>>(data[i]));
  }
}

template <typename Scalar>
void read_scalars(std::istream& in, Scalar* data, Eigen::Index count, const char* what) {
  if constexpr (std::endian::native == std::endian::little) {
    read_bytes(in, data, sizeof(Scalar) * static_cast<std::size_t>(count), what);
  } else {
    for (Eigen::Index i = 0; i < count; ++i) data[i] = std::bit_cast<Scalar>(read_uint<Bits<Scalar>>(in, what));
  }
}

template <typename Scalar>
void write_layer(std::ostream& out, const BasicDenseLayer<Scalar>& layer) {
  write_scalars(out, layer.weight.data(), layer.weight.size());
  write_scalars(out, layer.bias.data(), layer.bias.size());
}

template <typename Scalar>
void read_layer(std::istream& in, BasicDenseLayer<Scalar>& layer, const char* what) {
  read_scalars(in, layer.weight.data(), layer.weight.size(), what);
  read_scalars(in, layer.bias.data(), layer.bias.size(), what);
}

/// Magic, version and scalar size; throws naming the first mismatch.
void read_header(std::istream& in, const std::array<char, 8>& magic, std::size_t scalar_bytes,
                 const char* what) {
  std::array<char, 8> got{};
  read_bytes(in, got.data(), got.size(), what);
  if (got != magic) fail(std::string(what) + ": not a " + what + " stream (bad magic)");
  const auto version = read_uint<std::uint32_t>(in, what);
  if (version != kVersion) {
    fail(std::string(what) + ": format version " + std::to_string(version) + ", expected " +
         std::to_string(kVersion));
  }
  const auto bytes = read_uint<std::uint32_t>(in, what);
  if (bytes != scalar_bytes) {
    fail(std::string(what) + ": saved with " + std::to_string(bytes) + "-byte scalars, loading into " +
         std::to_string(scalar_bytes) + "-byte");
  }
}

void write_header(std::ostream& out, const std::array<char, 8>& magic, std::size_t scalar_bytes) {
  write_bytes(out, magic.data(), magic.size());
  write_uint(out, kVersion);
  write_uint(out, static_cast<std::uint32_t>(scalar_bytes));
}

void check_written(const std::ostream& out, const char* what) {
  if (!out) fail(std::string(what) + ": write failed");
}

}  // namespace

template <typename Scalar>
void save(std::ostream& out, const BasicMlp<Scalar>& net) {
  write_header(out, kMlpMagic, sizeof(Scalar));
  write_uint(out, static_cast<std::uint32_t>(net.output_activation()));
  write_uint(out, static_cast<std::uint32_t>(net.layer_sizes().size()));
  for (const Eigen::Index s : net.layer_sizes()) write_uint(out, static_cast<std::uint64_t>(s));
  for (const BasicDenseLayer<Scalar>& layer : net.layers()) write_layer(out, layer);
  check_written(out, "mlp save");
}

template <typename Scalar>
void load(std::istream& in, BasicMlp<Scalar>& net) {
  constexpr const char* what = "mlp load";
  read_header(in, kMlpMagic, sizeof(Scalar), what);
  const auto activation = read_uint<std::uint32_t>(in, what);
  if (activation != static_cast<std::uint32_t>(net.output_activation())) {
    fail(std::string(what) + ": output activation " + std::to_string(activation) + " in stream, net has " +
         std::to_string(static_cast<std::uint32_t>(net.output_activation())) + " (" +
         to_string(net.output_activation()) + ")");
  }
  const auto count = read_uint<std::uint32_t>(in, what);
  if (count != net.layer_sizes().size()) {
    fail(std::string(what) + ": " + std::to_string(count) + " layer sizes in stream, net has " +
         detail::sizes_string(net.layer_sizes()));
  }
  std::vector<Eigen::Index> sizes(count);
  for (Eigen::Index& s : sizes) s = static_cast<Eigen::Index>(read_uint<std::uint64_t>(in, what));
  if (sizes != net.layer_sizes()) {
    fail(std::string(what) + ": layer sizes " + detail::sizes_string(sizes) + " in stream, net has " +
         detail::sizes_string(net.layer_sizes()));
  }
  // Read into a copy and commit only when all of it arrived.
  std::vector<BasicDenseLayer<Scalar>> layers = net.layers();
  for (BasicDenseLayer<Scalar>& layer : layers) read_layer(in, layer, what);
  for (std::size_t l = 0; l < layers.size(); ++l) {
    net.layer(l).weight.swap(layers[l].weight);
    net.layer(l).bias.swap(layers[l].bias);
  }
}

template <typename Scalar>
void save(std::ostream& out, const BasicAdam<Scalar>& adam) {
  write_header(out, kAdamMagic, sizeof(Scalar));
  const auto& m = adam.first_moment();
  write_uint(out, static_cast<std::uint32_t>(m.size()));
  for (const BasicDenseLayer<Scalar>& layer : m) {
    write_uint(out, static_cast<std::uint64_t>(layer.weight.rows()));
    write_uint(out, static_cast<std::uint64_t>(layer.weight.cols()));
  }
  write_uint(out, adam.steps());
  for (const BasicDenseLayer<Scalar>& layer : m) write_layer(out, layer);
  for (const BasicDenseLayer<Scalar>& layer : adam.second_moment()) write_layer(out, layer);
  check_written(out, "adam save");
}

template <typename Scalar>
void load(std::istream& in, BasicAdam<Scalar>& adam) {
  constexpr const char* what = "adam load";
  read_header(in, kAdamMagic, sizeof(Scalar), what);
  std::vector<BasicDenseLayer<Scalar>> m = adam.first_moment();
  const auto count = read_uint<std::uint32_t>(in, what);
  if (count != m.size()) {
    fail(std::string(what) + ": " + std::to_string(count) + " layers in stream, optimiser has " +
         std::to_string(m.size()) + " (" + detail::shapes_string(m) + ")");
  }
  for (std::size_t l = 0; l < m.size(); ++l) {
    const auto rows = read_uint<std::uint64_t>(in, what);
    const auto cols = read_uint<std::uint64_t>(in, what);
    if (rows != static_cast<std::uint64_t>(m[l].weight.rows()) ||
        cols != static_cast<std::uint64_t>(m[l].weight.cols())) {
      fail(std::string(what) + ": layer " + std::to_string(l) + " is " + std::to_string(rows) + " x " +
           std::to_string(cols) + " in stream, optimiser has " + std::to_string(m[l].weight.rows()) +
           " x " + std::to_string(m[l].weight.cols()));
    }
  }
  const auto steps = read_uint<std::uint64_t>(in, what);
  std::vector<BasicDenseLayer<Scalar>> v = adam.second_moment();
  for (BasicDenseLayer<Scalar>& layer : m) read_layer(in, layer, what);
  for (BasicDenseLayer<Scalar>& layer : v) read_layer(in, layer, what);
  adam.set_state(steps, std::move(m), std::move(v));
}

template void save<float>(std::ostream&, const BasicMlp<float>&);
template void save<double>(std::ostream&, const BasicMlp<double>&);
template void load<float>(std::istream&, BasicMlp<float>&);
template void load<double>(std::istream&, BasicMlp<double>&);
template void save<float>(std::ostream&, const BasicAdam<float>&);
template void save<double>(std::ostream&, const BasicAdam<double>&);
template void load<float>(std::istream&, BasicAdam<float>&);
template void load<double>(std::istream&, BasicAdam<double>&);

}  // namespace dtec::nn
