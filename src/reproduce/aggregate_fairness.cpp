// The fairness variants' CSVs: new files beside each sweep figure's, so
// that its aggregate.csv keeps the rows and columns it always had.
#include <fmt/format.h>

#include <map>

#include "aggregate_detail.hpp"
#include "dtec/util/atomic_file.hpp"

namespace dtec::reproduce::aggregate_detail {
namespace fs = std::filesystem;

void write_fairness_variant_csvs(const Aggregates& a, const fs::path& out) {
  // Fig. 7's three parameters share a folder: one pair of files per figure.
  std::map<std::string, std::pair<std::string, std::string>> files;
  for (const SweepResult& r : a.sweeps) {
    if (r.fair.empty()) continue;
    const std::string key(sweep_key(r.parameter));
    auto& [variants, price] = files[sweep_figure(r.parameter)];
    if (variants.empty()) {
      variants = "parameter,value,algorithm,fairness,n" + tail_header() + fairness_header() + "\n";
      price =
          "parameter,value,algorithm,fairness,n,price_mean,price_ci95,"
          "jain_delivered_plain_mean,jain_delivered_fair_mean,"
          "longest_starvation_slots_plain_mean,longest_starvation_slots_fair_mean\n";
    }
    for (std::size_t v = 0; v < r.values.size(); ++v) {
      for (const FairSeries& f : r.fair) {
        const Tail& t = f.tail[v];
        const Tail& plain = r.tail[f.plain][v];
        const std::string head = fmt::format("{},{},{},{},{}", key, num(r.values[v]), f.algorithm,
                                             to_string(f.mode), t.reward.n);
        variants += head + tail_cells(t) + fairness_cells(t) + "\n";
        price += fmt::format("{},{},{},{},{},{},{}\n", head, num(f.price[v].mean),
                             num(f.price[v].ci95), num(plain.jain_delivered.mean),
                             num(t.jain_delivered.mean), num(plain.longest_starvation_slots.mean),
                             num(t.longest_starvation_slots.mean));
      }
    }
  }
  for (const auto& [figure, csvs] : files) {
    fs::create_directories(out / figure);
    write_file_atomic(out / figure / "fairness_variants.csv", csvs.first);
    write_file_atomic(out / figure / "price_of_fairness.csv", csvs.second);
  }
}

}  // namespace dtec::reproduce::aggregate_detail
