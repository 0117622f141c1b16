#pragma once
// The CSV files dtec writes and reads back (metrics.csv, users.csv): one
// reader of their lines, header and numbers. Private to the experiment module.
#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>
#include <type_traits>

#include "dtec/util/error.hpp"

namespace dtec::experiment::detail {

/// A cell as T, finite; InputError naming the file, line and column.
template <class T>
T parse_csv_number(std::string_view cell, std::string_view name, int line,
                   std::string_view column) {
  T value{};
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  bool ok = ec == std::errc() && ptr == end;
  if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(value);
  if (!ok) {
    throw InputError(fmt::format("{}:{}: column {}: expected a finite number, got '{}'", name,
                                 line, column, cell));
  }
  return value;
}

/// Splits `text` into lines of N cells, checks that every line ends in a
/// newline and has N cells and that line 1 is the header (`header(c)` the
/// name of column c; `kind` names the file in messages, e.g.
/// "metrics.csv"), and calls `row(line, cells)` for every line after it.
/// Returns the number of lines, header included.
template <std::size_t N, class Header, class Row>
int for_each_csv_row(std::string_view text, std::string_view name, std::string_view kind,
                     Header header, Row row) {
  std::array<std::string_view, N> cells;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) {
      throw InputError(fmt::format("{}:{}: truncated: the last line has no newline", name,
                                   line + 1));
    }
    const std::string_view cols = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line;
    std::size_t n = 0, start = 0;
    for (;;) {
      const std::size_t comma = cols.find(',', start);
      if (n < N) cells[n] = cols.substr(start, comma - start);
      ++n;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (n != N) {
      throw InputError(fmt::format("{}:{}: expected {} columns, got {}", name, line, N, n));
    }
    if (line == 1) {
      for (std::size_t c = 0; c < N; ++c) {
        if (cells[c] != header(c)) {
          throw InputError(fmt::format("{}:1: not a dtec {}: column {} is '{}', expected '{}'",
                                       name, kind, c + 1, cells[c], header(c)));
        }
      }
      continue;
    }
    row(line, cells);
  }
  return line;
}

}  // namespace dtec::experiment::detail
