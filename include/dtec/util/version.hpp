#pragma once
/// The version this build reports and stamps on what it writes (run.json,
/// summary.json); CMakeLists.txt's project VERSION says the same.
namespace dtec {

inline constexpr const char* kDtecVersion = "0.1.0";

}  // namespace dtec
