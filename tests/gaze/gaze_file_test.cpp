// Reader, writer and data-set listing of the Xu et al. gaze text format.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

#include "dtec/gaze/gaze_file_ref.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"
#include "gaze_test_util.hpp"

namespace dtec::gaze {
namespace {

using test::TempDir;
using test::write_text;

TEST(GazeReader, ReadsUsedColumnsAndIgnoresOthers) {
  TempDir dir;
  const auto path = dir / "a.txt";
  // Columns 0, 2 and 5 and everything after column 7 are not ours to judge
  // (but every row has as many columns as the first).
  write_text(path,
             "0.0,0,x,0.25,0.75,y,0.3,0.6,,,\n"
             "t,7,,1,0, anything ,0,1,extra,columns,here\n");
  const auto s = read_gaze_file(path);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].frame, 0);
  EXPECT_EQ(s[0].head_x, 0.25);
  EXPECT_EQ(s[0].head_y, 0.75);
  EXPECT_EQ(s[0].gaze_x, 0.3);
  EXPECT_EQ(s[0].gaze_y, 0.6);
  EXPECT_EQ(s[1].frame, 7);
  EXPECT_EQ(s[1].head_x, 1.0);
  EXPECT_EQ(s[1].head_y, 0.0);
  EXPECT_EQ(s[1].gaze_x, 0.0);
  EXPECT_EQ(s[1].gaze_y, 1.0);
}

TEST(GazeReader, AcceptsCrlfSpacesIntegralFramesAndTrailingEmptyLines) {
  const auto s = parse_gaze_text(
      "0, 12 ,0, 0.5 ,0.5,0,\t0.5,0.5\r\n1,13.0,0,0.5,0.5,0,0.5,0.125\r\n\r\n\n", "crlf.txt");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].frame, 12);
  EXPECT_EQ(s[0].head_x, 0.5);
  EXPECT_EQ(s[1].frame, 13);
  EXPECT_EQ(s[1].gaze_y, 0.125);
}

TEST(GazeReader, LastLineWithoutNewline) {
  const auto s = parse_gaze_text("0,1,0,0.5,0.5,0,0.5,0.5\n0,2,0,0.5,0.5,0,0.5,0.25", "x.txt");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].gaze_y, 0.25);
}

struct BadLine {
  const char* label;
  const char* text;
  int line;
  const char* says;  // part of the message
};

class GazeReaderBad : public ::testing::TestWithParam<BadLine> {};

TEST_P(GazeReaderBad, NamesFileAndLine) {
  TempDir dir;
  const auto path = dir / "bad.txt";
  write_text(path, GetParam().text);
  try {
    read_gaze_file(path);
    FAIL() << "accepted " << GetParam().label;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    const std::string where = path.string() + ":" + std::to_string(GetParam().line) + ":";
    EXPECT_NE(msg.find(where), std::string::npos) << msg;
    EXPECT_NE(msg.find(GetParam().says), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GazeReaderBad,
    ::testing::Values(
        BadLine{"too few columns", "0,0,0,0.5,0.5,0,0.5\n", 1, "got 7"},
        BadLine{"one column", "hello\n", 1, "at least 8"},
        BadLine{"text in head x", "0,0,0,0.5,0.5,0,0.5,0.5\n0,1,0,abc,0.5,0,0.5,0.5\n", 2,
                "column 3"},
        BadLine{"empty head y", "0,0,0,0.5,,0,0.5,0.5\n", 1, "column 4"},
        BadLine{"nan gaze y", "0,0,0,0.5,0.5,0,0.5,nan\n", 1, "column 7"},
        BadLine{"inf gaze x", "0,0,0,0.5,0.5,0,inf,0.5\n", 1, "column 6"},
        BadLine{"-inf head x", "0,0,0,-inf,0.5,0,0.5,0.5\n", 1, "column 3"},
        BadLine{"above 1", "0,0,0,0.5,0.5,0,1.5,0.5\n", 1, "[0, 1]"},
        BadLine{"below 0", "0,0,0,0.5,-0.01,0,0.5,0.5\n", 1, "column 4"},
        BadLine{"trailing text", "0,0,0,0.5,0.5,0,0.5abc,0.5\n", 1, "0.5abc"},
        BadLine{"fractional frame", "0,3.5,0,0.5,0.5,0,0.5,0.5\n", 1, "integer frame"},
        BadLine{"negative frame", "0,-2,0,0.5,0.5,0,0.5,0.5\n", 1, "column 1"},
        BadLine{"text frame", "0,first,0,0.5,0.5,0,0.5,0.5\n", 1, "column 1"},
        BadLine{"empty line inside", "0,0,0,0.5,0.5,0,0.5,0.5\n\n0,1,0,0.5,0.5,0,0.5,0.5\n", 2,
                "empty line"},
        BadLine{"ragged: a wider row", "0,0,0,0.5,0.5,0,0.5,0.5\n0,1,0,0.5,0.5,0,0.5,0.5,9\n", 2,
                "expected 8 comma-separated columns as on line 1, got 9"},
        BadLine{"ragged: a narrower row", "0,0,0,0.5,0.5,0,0.5,0.5,9,9\n0,1,0,0.5,0.5,0,0.5,0.5\n",
                2, "ragged rows"},
        BadLine{"bad third line after CRLF",
                "0,0,0,0.5,0.5,0,0.5,0.5\r\n0,1,0,0.5,0.5,0,0.5,0.5\r\n0,2,0,0.5,0.5,0,0.5\r\n", 3,
                "got 7"}),
    [](const auto& info) {
      std::string n = info.param.label;
      for (char& c : n) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return n;
    });

void expect_error_naming(const std::filesystem::path& path, const char* says) {
  try {
    read_gaze_file(path);
    FAIL() << "accepted " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(says), std::string::npos) << msg;
  }
}

TEST(GazeReader, EmptyFileIsAnError) {
  TempDir dir;
  write_text(dir / "empty.txt", "");
  expect_error_naming(dir / "empty.txt", "no gaze samples");
  write_text(dir / "blank.txt", "\n\r\n  \n");
  expect_error_naming(dir / "blank.txt", "no gaze samples");
}

TEST(GazeReader, MissingFileAndDirectoryAreErrors) {
  TempDir dir;
  expect_error_naming(dir / "absent.txt", "no such file");
  std::filesystem::create_directories(dir / "folder.txt");
  expect_error_naming(dir / "folder.txt", "directory");
}

TEST(GazeWriter, RoundTripIsExact) {
  TempDir dir;
  const double awkward[] = {
      0.1, 1.0 / 3.0, std::nextafter(1.0, 0.0), std::numeric_limits<double>::denorm_min(), 1e-300,
      0.0, 1.0,       0.7071067811865476};
  std::vector<GazeSample> in;
  std::int64_t frame = 0;
  for (const double a : awkward) {
    for (const double b : awkward) {
      in.push_back({frame, a, b, b, a});
      frame += 977;
    }
  }
  in.push_back({4000000000000LL, 0.5, 0.5, 0.5, 0.5});
  const auto path = dir / "rt.txt";
  write_gaze_file(path, in, 30.0);
  const auto out = read_gaze_file(path);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].frame, in[i].frame);
    EXPECT_EQ(std::memcmp(&out[i].head_x, &in[i].head_x, sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&out[i].head_y, &in[i].head_y, sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&out[i].gaze_x, &in[i].gaze_x, sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&out[i].gaze_y, &in[i].gaze_y, sizeof(double)), 0) << i;
  }
}

TEST(GazeWriter, WritesEightColumnsWithTimestamp) {
  TempDir dir;
  const std::vector<GazeSample> in = {{3, 0.25, 0.5, 0.125, 0.75}};
  write_gaze_file(dir / "one.txt", in, 30.0);
  // 3 frames at 30 Hz = 0.1 s.
  EXPECT_EQ(read_file(dir / "one.txt"), "0.1,3,0,0.25,0.5,0,0.125,0.75\n");
}

TEST(GazeWriter, RefusesSamplesTheReaderWouldReject) {
  TempDir dir;
  const std::vector<GazeSample> in = {{0, 0.5, 0.5, std::nan(""), 0.5}};
  EXPECT_THROW(write_gaze_file(dir / "nan.txt", in), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "nan.txt"));
}

TEST(GazeDataset, ListsBothLayoutsSorted) {
  const std::string line = "0,0,0,0.5,0.5,0,0.5,0.5\n";
  TempDir dir;
  write_text(dir / "Gaze_txt_files/p002/b.txt", line);
  write_text(dir / "Gaze_txt_files/p001/z.txt", line);
  write_text(dir / "Gaze_txt_files/p001/a.txt", line);
  write_text(dir / "Gaze_txt_files/p001/notes.md", "not gaze");
  write_text(dir / "Gaze_txt_files/other/c.txt", line);  // not a viewer folder
  const auto files = list_dataset(dir.path());
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].viewer, "p001");
  EXPECT_EQ(files[0].video, "a");
  EXPECT_EQ(files[1].video, "z");
  EXPECT_EQ(files[2].viewer, "p002");
  EXPECT_EQ(files[2].path, dir / "Gaze_txt_files/p002/b.txt");

  TempDir flat;
  write_text(flat / "p010/180._2017-10-13-10-28_ori_0.txt", line);
  const auto f2 = list_dataset(flat.path());
  ASSERT_EQ(f2.size(), 1u);
  EXPECT_EQ(f2[0].viewer, "p010");
  EXPECT_EQ(f2[0].video, "180._2017-10-13-10-28_ori_0");
}

TEST(GazeDataset, MissingOrEmptyIsAnError) {
  TempDir dir;
  EXPECT_THROW(list_dataset(dir / "absent"), InputError);
  EXPECT_THROW(list_dataset(dir.path()), InputError);
  std::filesystem::create_directories(dir / "Gaze_txt_files/p001");
  try {
    list_dataset(dir.path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no gaze files"), std::string::npos) << e.what();
  }
  write_text(dir / "plain", "x");
  EXPECT_THROW(list_dataset(dir / "plain"), InputError);
}

}  // namespace
}  // namespace dtec::gaze
