// The gaze cache reader (parse_trace, what load_trace calls on a file's
// bytes). A mutated file almost never keeps a valid checksum, so an input
// whose first byte is odd has the checksum of the rest written into its
// last 8 bytes first: the fuzzer then reaches the header and count checks
// behind it. The rest (data[1..]) is the file either way.
#include <string>

#include "dtec/gaze/gaze.hpp"
#include "dtec/util/binary_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  if (size == 0) return 0;
  std::string file(dtec::fuzz::as_text(data + 1, size - 1));
  if ((data[0] & 1) != 0 && file.size() >= 8) {
    const std::uint64_t h = dtec::bin::fnv1a64(std::string_view(file).substr(0, file.size() - 8));
    for (int i = 0; i < 8; ++i) file[file.size() - 8 + i] = static_cast<char>((h >> (8 * i)) & 0xFF);
  }
  dtec::fuzz::expect_only_input_errors([&] {
    const dtec::gaze::AttentionTrace t = dtec::gaze::parse_trace(file, "fuzz.bin");
    const int n = t.tiling.tile_rows * t.tiling.tile_cols;
    for (int slot = 0; slot < t.slots; ++slot) {
      for (int k = 0; k < t.users; ++k) {
        const auto& c = t.at(slot, k);
        dtec::fuzz::require(c[0] + c[1] + c[2] == n, "accepted counts do not sum to N");
      }
    }
  });
  return 0;
}
