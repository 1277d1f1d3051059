// Status of a kernel evaluation and the singularity tolerance.
#pragma once

#include <cstdint>

namespace locogen::runtime {

/// Result of a kernel that divides. kSingular means the configuration is on (or within the
/// tolerance of) the singular set of that quantity; the outputs are then set to zero and nothing
/// was divided by a vanishing denominator.
enum class Status : std::uint8_t {
  kOk = 0,
  kSingular = 1,
  kMissingInput = 2,  ///< a type-erased call lacked an input the quantity needs (null pointer)
};

/// The default relative tolerance of the singularity guard. A kernel is singular at r when one of
/// its denominator factors f satisfies |f(r)| <= tolerance * scale(f), where scale(f) is the sum
/// of the absolute values of f's terms (1 for a single sine or cosine). The test is dimensionless
/// and independent of the parameter units. docs/conventions.md, "Singular configurations".
template <typename Scalar>
constexpr Scalar DefaultTolerance() noexcept {
  if constexpr (sizeof(Scalar) <= 4) {
    return Scalar(1e-5);
  } else {
    return Scalar(1e-12);
  }
}

inline const char* ToString(Status s) noexcept {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kSingular: return "singular configuration";
    case Status::kMissingInput: return "missing input";
  }
  return "unknown status";
}

}  // namespace locogen::runtime
