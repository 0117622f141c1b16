#pragma once
/// Where a run's attention data comes from: the configured gaze source.
#include <cstdint>
#include <memory>

#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze.hpp"

namespace dtec::experiment {

/// The run's attention data for `slots` slots from the configured source
/// (synthetic, dataset or cache); the run seed picks the files.
std::shared_ptr<const gaze::AttentionTrace> make_attention_trace(const Config& config, int slots,
                                                                 std::uint64_t seed);

/// Whether the configured source has gaze samples (synthetic or dataset;
/// a cache holds only tile counts).
bool attention_has_gaze(const Config& config);

/// The gaze samples make_attention_trace(config, slots, seed) tiles, GoP by
/// GoP (the same assembly, recorded). Throws InputError for a cache source.
gaze::GazeTrace make_gaze_trace(const Config& config, int slots, std::uint64_t seed);

}  // namespace dtec::experiment
