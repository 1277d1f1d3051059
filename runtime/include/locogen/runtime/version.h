// Runtime version and the ABI that generated kernels are compiled against.
#pragma once

namespace locogen::runtime {

/// Bumped whenever the generated-kernel <-> runtime interface changes. Generated headers
/// static_assert on it, so stale kernels fail to compile instead of misbehaving.
inline constexpr int kAbiVersion = 1;

inline constexpr const char* kVersion = "0.1.0";

}  // namespace locogen::runtime
