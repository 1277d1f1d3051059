// A fuzz target's own findings (a contract the parsed result breaks): message and input on
// stderr, then abort, which libFuzzer reports as a crash and saves the input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace locogen::fuzz {

[[noreturn]] inline void Finding(const char* what, std::string_view input) {
  std::fprintf(stderr, "FINDING: %s\ninput: %.*s\n", what, static_cast<int>(input.size()), input.data());
  std::abort();
}

}  // namespace locogen::fuzz
