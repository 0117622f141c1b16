#pragma once
/// Gaze data → attention levels (docs/gaze.md): the whole interface of the
/// gaze module in one include, for callers that use several of its parts.
/// Each part has its own header:
///  - gaze_sample.hpp: GazeSample and the Xu et al. (CVPR 2018) text format;
///  - gaze_file_ref.hpp: GazeFileRef, the files of a data set;
///  - synthetic.hpp: the synthetic generator writing that format;
///  - tiling_params.hpp: TilingParams, the FoV tiling and the gaze tile;
///  - tile_counter.hpp: TileCounter, the heatmap of one GoP → N_{k,a};
///  - attention_trace.hpp: AttentionTrace, N_{k,a} of every slot and user;
///  - trace_assembly.hpp: long traces by random concatenation of files;
///  - trace_cache.hpp: the binary cache of a trace.
/// Knows nothing of the network model or of RL.
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/gaze/gaze_file_ref.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/synthetic.hpp"
#include "dtec/gaze/tile_counter.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/gaze/tiling_params.hpp"
#include "dtec/gaze/trace_assembly.hpp"
#include "dtec/gaze/trace_cache.hpp"
