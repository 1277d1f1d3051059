// Names in a spec (names.h): the rules for identifiers, the reserved names (the word lists are in
// names.def) and the default TeX names.
#include "names.h"

#include <algorithm>
#include <array>
#include <cstddef>

#include "locogen/spec/source_text.h"
#include "locogen/spec/spec_parser.h"

namespace locogen::gen {

namespace spec_internal {

namespace {

constexpr std::size_t kMaxNameLength = 64;

#define LOCOGEN_NAMES(table, ...) constexpr auto table = std::to_array<std::string_view>({__VA_ARGS__});
#include "names.def"
#undef LOCOGEN_NAMES

template <std::size_t N>
bool Contains(const std::array<std::string_view, N>& list, std::string_view s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

/// [A-Za-z][A-Za-z0-9_]*
bool HasIdentifierSyntax(std::string_view s) {
  if (s.empty() || !IsAsciiLetter(s.front())) return false;
  return std::all_of(s.begin(), s.end(), IsIdentChar);
}

bool IsCppKeyword(std::string_view s) { return Contains(kCppKeywords, s); }

/// The TeX for one part of a name: Greek letters get a backslash, single characters and digit
/// strings stay, longer words are upright.
std::string LatexAtom(const std::string& s) {
  if (s.empty()) return s;
  if (Contains(kGreekLetters, s)) return "\\" + s;
  if (s.size() == 1 || std::all_of(s.begin(), s.end(), IsDigit)) return s;
  std::string escaped;
  for (char c : s) {
    if (c == '_') escaped += '\\';
    escaped += c;
  }
  return "\\mathrm{" + escaped + "}";
}

}  // namespace

std::string CheckName(const std::string& name, bool symbol) {
  if (!HasIdentifierSyntax(name)) {
    return "invalid name '" + Excerpt(name) +
           "': a name must start with a letter and contain only letters, digits and '_'";
  }
  if (name.size() > kMaxNameLength) {
    return "invalid name '" + Excerpt(name) + "': it has " + std::to_string(name.size()) + " characters, at most " +
           std::to_string(kMaxNameLength) + " are allowed";
  }
  if (IsCppKeyword(name)) return "invalid name '" + name + "': it is a C++ keyword";
  if (name.find("__") != std::string::npos) {
    return "invalid name '" + name + "': names containing '__' are reserved in C++";
  }
  const bool macro_prefix = std::any_of(kMacroPrefixes.begin(), kMacroPrefixes.end(),
                                        [&](std::string_view p) { return name.rfind(p, 0) == 0; });
  if (Contains(kMacroNames, name) || macro_prefix) {
    return "invalid name '" + name +
           "': it is (or looks like) a C/C++ library macro, which the generated code cannot use";
  }
  if (symbol && Contains(kReservedNames, name)) {
    return "invalid name '" + name + "': it is reserved (" + Join(kReservedNames, " ") + " are reserved)";
  }
  return "";
}

std::string CheckParameterName(const std::string& name) {
  if (!Contains(kReservedParameterNames, name)) return "";
  return "invalid name '" + name + "': it is used by the generated Params struct (" +
         Join(kReservedParameterNames, " ") + " are reserved)";
}

std::string CheckModelName(const std::string& name) {
  if (!Contains(kReservedModelNames, name)) return "";
  return "invalid model name '" + name + "': the generated namespace locogen::models::" + name +
         " and the CMake target locogen::" + name + " would clash (" + Join(kReservedModelNames, " ") +
         " are reserved)";
}

bool IsFunctionName(std::string_view name) { return Contains(kFunctions, name); }

std::string FunctionList() { return Join(kFunctions, ", "); }

}  // namespace spec_internal

std::string DefaultLatexName(const std::string& name) {
  std::string base = name;
  std::string sub;
  const std::size_t underscore = name.find('_');
  if (underscore != std::string::npos) {
    base = name.substr(0, underscore);
    sub = name.substr(underscore + 1);
  } else {
    std::size_t k = name.size();
    while (k > 0 && spec_internal::IsDigit(name[k - 1])) --k;
    if (k > 0 && k < name.size()) {
      base = name.substr(0, k);
      sub = name.substr(k);
    }
  }
  if (base.empty()) return spec_internal::LatexAtom(name);
  std::string out = spec_internal::LatexAtom(base);
  if (!sub.empty()) out += "_{" + spec_internal::LatexAtom(sub) + "}";
  return out;
}

bool IsValidIdentifier(const std::string& name) {
  return spec_internal::HasIdentifierSyntax(name) && !spec_internal::IsCppKeyword(name);
}

}  // namespace locogen::gen
