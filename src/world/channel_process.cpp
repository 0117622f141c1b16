#include "dtec/world/channel_process.hpp"

namespace dtec::world {

void RayleighChannel::reset(std::uint64_t seed) { stream_ = make_rng(seed, RngStream::kFading); }

void RayleighChannel::draw(std::span<double> gains) {
  for (double& h : gains) h = stream_.exponential();
}

void RayleighChannel::save_state(bin::ArchiveWriter& archive) const {
  archive.field("fading stream", stream_.state());
}

void RayleighChannel::load_state(bin::ArchiveReader& archive) {
  Rng::State s{};
  archive.field("fading stream", s);
  stream_.set_state(s);
}

std::unique_ptr<ChannelProcess> make_channel_process(const model::SystemParams&,
                                                     const WorldConfig&) {
  // One model so far; the configuration will name the others.
  return std::make_unique<RayleighChannel>();
}

}  // namespace dtec::world
