// Shared by the libFuzzer harnesses: what counts as a finding. An input may be rejected only by
// the errors the command line turns into one line and exit code 2 (ConfigError, ModelError,
// std::invalid_argument) or, for records, any std::exception (resume redoes a damaged record);
// any other exception, a crash or a sanitizer report is a finding.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tov::fuzz {

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "finding: %s\n", what);
  std::abort();
}

template <typename Array>
void requireFinite(const Array& a, const char* what) {
  for (double v : a)
    if (!std::isfinite(v)) finding(what);
}

}  // namespace tov::fuzz
