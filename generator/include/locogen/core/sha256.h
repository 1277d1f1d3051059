// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits. Used to stamp generated
// headers with the hash of their spec so stale snapshots are detectable.
#pragma once

#include <string>

namespace locogen::gen {

std::string Sha256Hex(const std::string& bytes);

}  // namespace locogen::gen
