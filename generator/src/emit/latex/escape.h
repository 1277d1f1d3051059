// Free text from the spec (names, units, descriptions) for LaTeX text mode. Internal to the LaTeX
// emitter.
#pragma once

#include <string>

namespace locogen::gen::latex {

/// ASCII specials escaped; Latin-1 and Latin Extended-A as written where OT1 has them; Greek as
/// math symbols; anything else as [U+XXXX].
std::string Escape(const std::string& s);

}  // namespace locogen::gen::latex
