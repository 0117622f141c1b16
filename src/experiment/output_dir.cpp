#include "dtec/experiment/output_dir.hpp"

#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {

void check_output_dir(const std::filesystem::path& dir, bool force) {
  require_creatable_dir(dir, "output directory");
  std::error_code ec;
  if (force || !std::filesystem::exists(dir, ec)) return;
  for (const char* name : {"run.json", "checkpoint.bin", "metrics.csv", "users.csv", "summary.json"}) {
    if (std::filesystem::exists(dir / name, ec)) {
      throw InputError((dir / name).string() +
                       ": the output directory already holds a run; choose another --out, "
                       "continue it with `dtec run --resume DIR`, or pass --force to overwrite");
    }
  }
}

void prepare_output_dir(const std::filesystem::path& dir, bool force) {
  check_output_dir(dir, force);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create output directory (" + ec.message() + ")");
}

}  // namespace dtec::experiment
