// Small dense linear algebra the generated wrappers need, allocation-free.
#pragma once

namespace locogen::runtime {

/// Singular values (descending) of a rows x cols matrix stored column-major (element (i, j) at
/// a[i + rows * j]), rows <= 3, by one-sided Jacobi rotations of the rows (Hestenes): accurate to
/// a few ulps relative to each singular value for well-scaled rows. Writes `rows` values.
void SingularValues(const double* a, int rows, int cols, double* out) noexcept;

}  // namespace locogen::runtime
