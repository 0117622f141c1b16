// The Xu et al. (CVPR 2018) gaze text format: reader, writer and data-set
// listing. Rules and their reasons are in docs/gaze.md.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>

#include "dtec/gaze/gaze_file_ref.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::gaze {
namespace {

constexpr std::size_t kMinColumns = 8;

/// What a bad value looked like, cut short so that a binary file fed to
/// the reader does not flood the terminal.
std::string shown(std::string_view v) {
  constexpr std::size_t kMax = 40;
  std::string s = "\"";
  s.append(v.substr(0, kMax));
  if (v.size() > kMax) s += "...";
  s += "\"";
  return s;
}

std::string_view trim(std::string_view v) {
  while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
  while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
  return v;
}

[[noreturn]] void fail(std::string_view name, std::size_t line, const std::string& what) {
  throw InputError(std::string(name) + ":" + std::to_string(line) + ": " + what);
}

/// A direction fraction: finite and in [0, 1].
double parse_fraction(std::string_view field, int column, const char* label, std::string_view name,
                      std::size_t line) {
  const std::string_view v = trim(field);
  double x = 0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || ptr != v.data() + v.size() || !std::isfinite(x) ||
      x < 0.0 || x > 1.0) {
    fail(name, line,
         "column " + std::to_string(column) + " (" + label +
             "): expected a number in [0, 1], got " + shown(field));
  }
  return x;
}

/// The frame index: a non-negative integer. An integral decimal ("12.0")
/// is accepted because spreadsheet-exported copies of the data set write
/// integers that way; "12.5" is not.
std::int64_t parse_frame(std::string_view field, std::string_view name, std::size_t line) {
  const std::string_view v = trim(field);
  const char* end = v.data() + v.size();
  std::int64_t n = 0;
  auto [ptr, ec] = std::from_chars(v.data(), end, n);
  if (!v.empty() && ec == std::errc() && ptr == end && n >= 0) return n;
  double x = 0;
  auto [dptr, dec] = std::from_chars(v.data(), end, x);
  if (!v.empty() && dec == std::errc() && dptr == end && std::isfinite(x) && x >= 0 && x < 9.0e18 &&
      x == std::floor(x)) {
    return static_cast<std::int64_t>(x);
  }
  fail(name, line,
       "column 1 (frame): expected a non-negative integer frame index, got " + shown(field));
}

/// `columns` is the first line's column count (0 before it is read): rows
/// of another width mean a damaged or spliced file, so they are refused.
GazeSample parse_line(std::string_view ln, std::string_view name, std::size_t line,
                      std::size_t& columns) {
  if (trim(ln).empty()) {
    fail(name, line,
         "expected at least 8 comma-separated columns, got an empty line (only trailing empty "
         "lines are allowed)");
  }
  const auto width = static_cast<std::size_t>(1 + std::count(ln.begin(), ln.end(), ','));
  if (width >= kMinColumns && columns != 0 && width != columns) {
    fail(name, line,
         "expected " + std::to_string(columns) + " comma-separated columns as on line 1, got " +
             std::to_string(width) + " (ragged rows): " + shown(ln));
  }
  if (columns == 0) columns = width;
  std::array<std::string_view, kMinColumns> col;
  std::size_t n = 0;
  std::size_t start = 0;
  while (n < kMinColumns) {
    const std::size_t comma = ln.find(',', start);
    col[n++] =
        ln.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (n < kMinColumns) {
    fail(
        name, line,
        "expected at least 8 comma-separated columns, got " + std::to_string(n) + ": " + shown(ln));
  }
  GazeSample s;
  s.frame = parse_frame(col[1], name, line);
  s.head_x = parse_fraction(col[3], 3, "head x", name, line);
  s.head_y = parse_fraction(col[4], 4, "head y", name, line);
  s.gaze_x = parse_fraction(col[6], 6, "gaze x", name, line);
  s.gaze_y = parse_fraction(col[7], 7, "gaze y", name, line);
  return s;
}

void append_number(std::string& out, double x) {
  char buf[32];
  // Shortest form that reads back to the same double (C++17 to_chars).
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

void append_number(std::string& out, std::int64_t x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

bool is_fraction(double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; }

/// "p" followed by digits: the viewer folders of the data set.
bool is_viewer_dir(const std::string& name) {
  return name.size() >= 2 && name[0] == 'p' &&
         std::all_of(name.begin() + 1, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

std::vector<GazeSample> parse_gaze_text(std::string_view text, std::string_view name) {
  // Trailing empty lines (an editor's final newlines) are not data; an
  // empty line between samples is, most likely, a damaged file.
  std::size_t end = text.size();
  while (end > 0 && (text[end - 1] == '\n' || text[end - 1] == '\r' || text[end - 1] == ' ' ||
                     text[end - 1] == '\t')) {
    --end;
  }
  std::vector<GazeSample> out;
  out.reserve(end / 48 + 1);
  std::size_t pos = 0;
  std::size_t line = 0;
  std::size_t columns = 0;
  while (pos < end) {
    ++line;
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos || nl > end) nl = end;
    std::string_view ln = text.substr(pos, nl - pos);
    if (!ln.empty() && ln.back() == '\r') ln.remove_suffix(1);
    out.push_back(parse_line(ln, name, line, columns));
    pos = nl + 1;
  }
  if (out.empty()) throw InputError(std::string(name) + ": no gaze samples (the file is empty)");
  return out;
}

std::vector<GazeSample> read_gaze_file(const std::filesystem::path& path) {
  return parse_gaze_text(read_file(path), path.string());
}

void write_gaze_file(const std::filesystem::path& path, std::span<const GazeSample> samples,
                     double frame_rate_hz) {
  if (!(frame_rate_hz > 0) || !std::isfinite(frame_rate_hz)) {
    throw InputError(path.string() + ": frame rate must be positive, got " +
                     std::to_string(frame_rate_hz));
  }
  std::string out;
  out.reserve(samples.size() * 96);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const GazeSample& s = samples[i];
    // Refuse what the reader would reject, so every written file reads back.
    if (s.frame < 0 || !is_fraction(s.head_x) || !is_fraction(s.head_y) || !is_fraction(s.gaze_x) ||
        !is_fraction(s.gaze_y)) {
      throw InputError(path.string() + ": sample " + std::to_string(i) +
                       ": expected a non-negative frame and directions in [0, 1]");
    }
    append_number(out, static_cast<double>(s.frame) / frame_rate_hz);
    out += ',';
    append_number(out, s.frame);
    out += ",0,";
    append_number(out, s.head_x);
    out += ',';
    append_number(out, s.head_y);
    out += ",0,";
    append_number(out, s.gaze_x);
    out += ',';
    append_number(out, s.gaze_y);
    out += '\n';
  }
  write_file_atomic(path, out);
}

std::vector<GazeFileRef> list_dataset(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const std::string expected =
      " (expected a gaze data set: DIR/Gaze_txt_files/pNNN/*.txt or DIR/pNNN/*.txt)";
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InputError(dir.string() + ": no such directory" + expected);
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a directory" + expected);
  const fs::path root = fs::is_directory(dir / "Gaze_txt_files", ec) ? dir / "Gaze_txt_files" : dir;
  std::vector<GazeFileRef> files;
  try {
    for (const auto& viewer : fs::directory_iterator(root)) {
      const std::string vname = viewer.path().filename().string();
      if (!viewer.is_directory() || !is_viewer_dir(vname)) continue;
      for (const auto& f : fs::directory_iterator(viewer.path())) {
        if (f.is_regular_file() && f.path().extension() == ".txt") {
          files.push_back({vname, f.path().stem().string(), f.path()});
        }
      }
    }
  } catch (const fs::filesystem_error& e) {
    throw InputError(root.string() + ": cannot list (" + e.code().message() + ")");
  }
  if (files.empty()) throw InputError(root.string() + ": no gaze files" + expected);
  // Directory iteration order is unspecified; sorting makes assembly
  // reproducible across file systems.
  std::sort(files.begin(), files.end(), [](const GazeFileRef& a, const GazeFileRef& b) {
    if (a.viewer != b.viewer) return a.viewer < b.viewer;
    return a.path.filename().string() < b.path.filename().string();
  });
  return files;
}

}  // namespace dtec::gaze
