// Diagnostics: errors tied to a position in a spec file, printed as
//   SPEC:LINE:COL: error: MESSAGE
// in the style of compilers and LLVM TableGen, so editors can jump to them.
#pragma once

#include <stdexcept>
#include <string>

namespace locogen::gen {

/// A position in a source file. `line` and `column` are 1-based; 0 means unknown.
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

/// Formats `file:line:col: error: message` (omitting unknown parts).
std::string FormatDiagnostic(const SourceLoc& loc, const std::string& message);

/// The one error type the generator throws for bad user input (specs, gaits, expressions).
/// `what()` is the formatted diagnostic; `message()` the bare text.
class SpecError : public std::runtime_error {
 public:
  SpecError(SourceLoc loc, const std::string& message);

  const SourceLoc& loc() const noexcept { return loc_; }
  const std::string& message() const noexcept { return message_; }

 private:
  SourceLoc loc_;
  std::string message_;
};

}  // namespace locogen::gen
