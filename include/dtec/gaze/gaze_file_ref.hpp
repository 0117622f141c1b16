#pragma once
/// The files of a gaze data set laid out as Xu et al.'s (docs/gaze.md).
#include <filesystem>
#include <string>
#include <vector>

namespace dtec::gaze {

/// One (viewer, video) file of a data set.
struct GazeFileRef {
  std::string viewer;  ///< e.g. "p001"
  std::string video;   ///< file stem
  std::filesystem::path path;
};

/// Lists the files of a data set: `dir/Gaze_txt_files/pNNN/*.txt` or
/// `dir/pNNN/*.txt`, sorted (so assembly is deterministic). Throws
/// InputError if the folder is missing or holds no gaze file.
std::vector<GazeFileRef> list_dataset(const std::filesystem::path& dir);

}  // namespace dtec::gaze
