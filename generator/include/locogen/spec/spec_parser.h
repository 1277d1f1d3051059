// Spec parsing: YAML text -> validated ModelSpec (docs/spec-format.md). Throws SpecError.
#pragma once

#include <exception>
#include <map>
#include <string>

#include <ginac/ginac.h>
#include <yaml-cpp/yaml.h>

#include "locogen/core/diagnostics.h"
#include "locogen/spec/model_spec.h"

namespace locogen::gen {

/// Reads and validates the spec at `path`. Diagnostics name `path` as given.
ModelSpec ParseSpecFile(const std::string& path);

/// Parses spec text; `display_path` is used in diagnostics and ModelSpec::path.
ModelSpec ParseSpecText(const std::string& text, const std::string& display_path);

/// A spec or gait file loaded as its single YAML document.
struct YamlSource {
  std::string text;  ///< the raw text without a leading byte order mark (yaml-cpp's positions count in it)
  YAML::Node root;
};

/// Checks raw YAML text (size, UTF-8, control characters, line ends, one document, closed quotes)
/// and loads it; every problem is a SpecError at its position. `kind` names the file in messages
/// ("spec", "gait file"); `expected` says what an empty file should have held.
YamlSource LoadYamlSource(const std::string& text, const std::string& display_path, const std::string& kind,
                          const std::string& expected);

/// A yaml-cpp mark as a 1-based SourceLoc in `path` (line 1, column 1 when the mark is unset).
SourceLoc MarkLoc(const YAML::Mark& mark, const std::string& path);

/// Returns read(): SpecErrors pass through, yaml-cpp errors become SpecErrors at their mark (the
/// root's when unset), anything else an "internal error while reading the WHAT" at the root.
template <typename Read>
auto ReadYamlRoot(const YamlSource& source, const std::string& display_path, const std::string& what, Read&& read)
    -> decltype(read()) {
  const SourceLoc root_loc = MarkLoc(source.root.Mark(), display_path);
  try {
    return read();
  } catch (const SpecError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw SpecError(e.mark.line >= 0 ? MarkLoc(e.mark, display_path) : root_loc, e.msg);
  } catch (const std::exception& e) {
    throw SpecError(root_loc, "internal error while reading the " + what + ": " + e.what());
  } catch (...) {
    throw SpecError(root_loc, "internal error while reading the " + what);
  }
}

/// The whole file at `path`; SpecError "cannot read KIND" (line 0) if it cannot be read.
std::string ReadSourceFile(const std::string& path, const std::string& kind);

/// Parses one expression over `symbols` (name -> GiNaC symbol) with exact decimals, `pi`, and the
/// functions sin cos tan exp log sqrt. `loc` locates the text for diagnostics (the column is
/// advanced by the offset of an error inside the text when known).
GiNaC::ex ParseExpression(const std::string& text, const std::map<std::string, GiNaC::ex>& symbols,
                          const SourceLoc& loc);

/// Default TeX name of an identifier: alpha1 -> \alpha_{1}, m1 -> m_{1}, l_front -> l_{\mathrm{front}}.
std::string DefaultLatexName(const std::string& name);

/// True for C++ identifiers that are not keywords and do not start with an underscore.
bool IsValidIdentifier(const std::string& name);

}  // namespace locogen::gen
