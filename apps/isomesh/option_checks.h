#pragma once
// The one place where option values are judged. Every command gives each of
// its options one of these validators (CLI11 runs them on the text as typed,
// before any conversion, so NaN, Inf, an empty string, 2^64 or a stray comma
// are errors, not a silent default or a wrapped value), and calls the
// after-parse checks for what one option alone cannot tell: outputs that name
// one file, work too large for the machine. A failure is exit code 2 and one
// line naming the option.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace isomesh::cli {

// A finite real number (no NaN, no Inf, nothing after it).
CLI::Validator finite_real();
// A finite real number in [lo, hi].
CLI::Validator real_in(double lo, double hi);
// A finite real number > 0 and <= hi.
CLI::Validator positive_real(double hi = 1e300);
// A whole number in [lo, hi], read without wraparound (2^64 is out of range, not 0).
CLI::Validator whole_in(std::int64_t lo, std::int64_t hi);
// Not the empty string (an empty value would read as "not given").
CLI::Validator non_empty();
// One of `names`; else "unknown <what> 'x' (<what>s: a, b, c)".
CLI::Validator one_of(std::vector<std::string> names, const std::string& what);
// Worker threads: 0 (all cores) to max_thread_count().
CLI::Validator thread_count();

// A comma-separated list whose every item passes `item` (and none is empty).
// Register the option without a delimiter (CLI11 drops empty items) and
// split with split_list() afterwards.
CLI::Validator list_of(const CLI::Validator& item);
std::vector<std::string> split_list(const std::vector<std::string>& given);

// Registers a repeatable comma-separated list option filling `target`
// (which holds the default): every item must pass `item`, none may be empty.
template <class T>
CLI::Option* add_list_option(CLI::App& cmd, const std::string& name, std::vector<T>& target, const std::string& help,
                             const CLI::Validator& item) {
  std::string shown_default;
  for (const T& v : target) shown_default += (shown_default.empty() ? "" : ",") + CLI::detail::to_string(v);
  return cmd
      .add_option_function<std::vector<std::string>>(
          name,
          [&target](const std::vector<std::string>& given) {
            target.clear();
            for (const std::string& s : split_list(given)) {
              T v{};
              CLI::detail::lexical_cast(s, v);  // the validator has checked it
              target.push_back(v);
            }
          },
          help)
      ->check(list_of(item))
      ->default_str(shown_default);
}

// Throws InputError "<what>: needs <bytes>; the machine has <physical memory>"
// when `bytes` exceed the machine's physical memory.
void check_memory(double bytes, const std::string& what);
// Physical memory of the machine in bytes.
double physical_memory();
// "6.4 GB"
std::string bytes_text(double bytes);

// Throws InputError when two of the outputs (option name, path; empty paths
// skipped) are one file: the same path, or, for files that exist, the same
// device and inode.
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

}  // namespace isomesh::cli
