// Spec parsing: YAML text -> validated ModelSpec. The contract is docs/spec-format.md; every
// problem is reported as a SpecError at the offending YAML node (1-based line and column).
//
// Expressions are scanned before GiNaC sees them: the scan reads numeric literals as exact
// rationals (0.16 -> 4/25), checks every name (declared parameter, allowed shape variable, allowed
// function) so that errors name the culprit, and bounds the nesting depth so GiNaC's
// recursive-descent parser cannot exhaust the stack. GiNaC then parses the text with placeholders
// for the literals, and the exact values go in once the tree has been checked.
#include "locogen/spec/spec_parser.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <exception>
#include <fstream>
#include <iterator>
#include <limits>
#include <new>
#include <optional>
#include <set>
#include <stdexcept>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace locogen::gen {

int ModelSpec::num_wheels() const {
  return static_cast<int>(
      std::count_if(links.begin(), links.end(), [](const Link& l) { return l.wheel.has_value(); }));
}

namespace {

constexpr int kMinLinks = 2;
constexpr int kMaxLinks = 12;
constexpr std::size_t kMaxSpecBytes = std::size_t{1} << 20;  // a spec is a few kilobytes
constexpr std::size_t kMaxNameLength = 64;
constexpr std::size_t kMaxParameters = 256;
constexpr int kMaxParenDepth = 128;         // GiNaC's parser recurses once per level
constexpr int kMaxUnaryOperators = 256;     // ... and once per unary sign
constexpr long kMaxLiteralExponent = 1000;  // |decimal exponent| of an exact literal
constexpr long kMaxLiteralMagnitude = 300;  // |decimal exponent| of a literal's value: doubles
constexpr std::size_t kMaxExponentDigits = 6;
constexpr std::size_t kMaxLiteralDigits = 1000;
constexpr int kMaxExponent = 1000;        // |constant exponent| in an expression
constexpr double kMaxExactBits = 100000;  // size of an exactly computed power
// The derivation multiplies, differentiates and factors polynomials in the parameters (GiNaC's
// multivariate factorisation is exponential in the worst case): an expression may have at most
// this degree (L^12, (L + d)^12, m*L^11) ...
constexpr int kMaxDegree = 12;
// ... and use at most this many distinct parameters.
constexpr std::size_t kMaxExpressionParameters = 16;

// clang-format off
constexpr auto kCppKeywords = std::to_array<std::string_view>({
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand",
    "bitor", "bool", "break", "case", "catch", "char", "char8_t",
    "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval",
    "constexpr", "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield",
    "decltype", "default", "delete", "do", "double", "dynamic_cast", "else",
    "enum", "explicit", "export", "extern", "false", "float", "for",
    "friend", "goto", "if", "inline", "int", "long", "mutable",
    "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator",
    "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
    "requires", "return", "short", "signed", "sizeof", "static", "static_assert",
    "static_cast", "struct", "switch", "template", "this", "thread_local", "throw",
    "true", "try", "typedef", "typeid", "typename", "union", "unsigned",
    "using", "virtual", "void", "volatile", "wchar_t", "while", "xor",
    "xor_eq"});

// Names that cannot be parameters or shape variables. Euler and Catalan are GiNaC constants that
// GiNaC's parser resolves before the symbol table, so a symbol of that name could never be used.
constexpr auto kReservedNames = std::to_array<std::string_view>({
    "theta", "x", "y", "t", "pi", "Pi", "I", "e", "sin", "cos",
    "tan", "exp", "log", "sqrt", "Euler", "Catalan"});

constexpr auto kFunctions = std::to_array<std::string_view>({
    "sin", "cos", "tan", "exp", "log", "sqrt"});

// Names the generated C++ cannot use: macros of the headers the kernels include (<cmath>,
// <cstdlib>, <cerrno>, <climits>, <cfloat>) and of GNU dialects.
constexpr auto kMacroNames = std::to_array<std::string_view>({
    "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "errno", "EOF", "EDOM", "ERANGE",
    "EILSEQ", "EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX", "MB_CUR_MAX", "BUFSIZ", "FILENAME_MAX",
    "FOPEN_MAX", "TMP_MAX", "L_tmpnam", "SEEK_SET", "SEEK_CUR", "SEEK_END", "CHAR_BIT",
    "CHAR_MIN", "CHAR_MAX", "SCHAR_MIN", "SCHAR_MAX", "UCHAR_MAX", "SHRT_MIN", "SHRT_MAX",
    "USHRT_MAX", "INT_MIN", "INT_MAX", "UINT_MAX", "LONG_MIN", "LONG_MAX", "ULONG_MAX",
    "LLONG_MIN", "LLONG_MAX", "ULLONG_MAX", "MATH_ERRNO", "MATH_ERREXCEPT", "math_errhandling",
    "assert", "offsetof", "setjmp", "va_arg", "va_start", "va_end", "va_copy", "stdin", "stdout",
    "stderr", "linux", "unix", "i386"});
// Prefixes of macro families (M_PI, FP_NAN, DBL_MAX, INT32_MAX, EIGEN_..., LOCOGEN_...).
constexpr auto kMacroPrefixes = std::to_array<std::string_view>({
    "M_", "FP_", "DBL_", "FLT_", "LDBL_", "INT8_", "INT16_", "INT32_", "INT64_", "UINT8_",
    "UINT16_", "UINT32_", "UINT64_", "INTMAX_", "UINTMAX_", "INTPTR_", "UINTPTR_", "SIZE_",
    "PTRDIFF_", "WCHAR_", "EIGEN_", "LOCOGEN_"});
// Parameters are members of the generated Params<Scalar> struct ...
constexpr auto kReservedParameterNames = std::to_array<std::string_view>({
    "Scalar", "Params", "Defaults"});
// ... and the model is a namespace inside locogen::models and a CMake target locogen::NAME.
constexpr auto kReservedModelNames = std::to_array<std::string_view>({
    "std", "runtime", "Eigen", "builtin_models", "gen"});

constexpr auto kGreekLetters = std::to_array<std::string_view>({
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota",
    "kappa", "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau",
    "upsilon", "phi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda",
    "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi", "Omega"});
// clang-format on

template <std::size_t N>
bool Contains(const std::array<std::string_view, N>& list, std::string_view s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

bool IsAsciiLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsIdentChar(char c) { return IsAsciiLetter(c) || IsDigit(c) || c == '_'; }
bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool IsCppKeyword(std::string_view s) { return Contains(kCppKeywords, s); }
bool IsReservedName(std::string_view s) { return Contains(kReservedNames, s); }

/// [A-Za-z][A-Za-z0-9_]*
bool HasIdentifierSyntax(std::string_view s) {
  if (s.empty() || !IsAsciiLetter(s.front())) return false;
  return std::all_of(s.begin(), s.end(), IsIdentChar);
}

template <typename Container>
std::string Join(const Container& items, std::string_view sep) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += sep;
    out += item;
  }
  return out;
}

/// An expression's text for messages: one line, at most 60 characters.
std::string Excerpt(const std::string& text) {
  std::string out;
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    out += (byte < 0x20 || byte == 0x7f) ? ' ' : c;  // control characters (from YAML escapes)
  }
  constexpr std::size_t kMax = 60;
  if (out.size() > kMax) {
    std::size_t cut = kMax - 3;
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xc0U) == 0x80U) --cut;  // UTF-8
    out = out.substr(0, cut) + "...";
  }
  return out;
}

std::string FormatNumber(double v) {
  if (v == 0) v = 0;  // no "-0"
  std::ostringstream os;
  os << v;
  return os.str();
}

/// GiNaC's parse_error text is "GiNaC: parse error at line L, column C: MSG\n[function(file)]";
/// keep MSG.
std::string CleanGinacMessage(const std::string& what) {
  std::string msg = what;
  const std::size_t at = msg.find("parse error at line ");
  if (at != std::string::npos) {
    const std::size_t colon = msg.find(": ", at);
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
  }
  const std::size_t nl = msg.find('\n');
  if (nl != std::string::npos) msg = msg.substr(0, nl);
  return msg;
}

/// The first line of an exception's text, without GiNaC's "function(): " prefix
/// ("power::eval(): division by zero" -> "division by zero").
std::string FirstLine(const std::string& what) {
  const std::size_t nl = what.find('\n');
  std::string line = nl == std::string::npos ? what : what.substr(0, nl);
  const std::size_t call = line.find("(): ");
  if (call != std::string::npos &&
      std::all_of(line.begin(), line.begin() + static_cast<std::ptrdiff_t>(call),
                  [](char c) { return IsIdentChar(c) || c == ':'; })) {
    line = line.substr(call + 4);
  }
  return line;
}

std::string DescribeChar(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte < 0x20 || byte >= 0x7f) {
    static constexpr char kHex[] = "0123456789abcdef";
    return std::string("byte 0x") + kHex[byte >> 4] + kHex[byte & 0xf];
  }
  return std::string("'") + c + "'";
}

/// The length of the UTF-8 sequence starting at s[i] (1..4), or 0 if it is not well-formed
/// (overlong forms, surrogates and code points above U+10FFFF are not). `cp` is its code point.
std::size_t Utf8Sequence(std::string_view s, std::size_t i, char32_t* cp) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t len = 0;
  char32_t v = 0;
  if (c < 0x80) {
    *cp = c;
    return 1;
  }
  if (c >= 0xc2 && c <= 0xdf) {
    len = 2;
    v = c & 0x1fU;
  } else if (c >= 0xe0 && c <= 0xef) {
    len = 3;
    v = c & 0x0fU;
  } else if (c >= 0xf0 && c <= 0xf4) {
    len = 4;
    v = c & 0x07U;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    if ((b(i + k) & 0xc0U) != 0x80U) return 0;
    v = (v << 6) | (b(i + k) & 0x3fU);
  }
  const char32_t min = len == 2 ? 0x80 : len == 3 ? 0x800 : 0x10000;
  if (v < min || v > 0x10ffff || (v >= 0xd800 && v <= 0xdfff)) return 0;
  *cp = v;
  return len;
}

/// Characters YAML does not allow in a stream (outside its escapes): C0 and C1 controls other
/// than tab, line feed, carriage return and NEL; DEL; U+FFFE and U+FFFF.
bool IsYamlForbidden(char32_t cp) {
  if (cp == '\t' || cp == '\n' || cp == '\r' || cp == 0x85) return false;
  return cp < 0x20 || cp == 0x7f || (cp >= 0x80 && cp <= 0x9f) || cp == 0xfffe || cp == 0xffff;
}

std::string HexByte(unsigned char byte) {
  static constexpr char kHex[] = "0123456789abcdef";
  return std::string("0x") + kHex[byte >> 4] + kHex[byte & 0xf];
}

/// The raw text of a spec or gait file (`kind` in messages) must be a YAML stream of reasonable size: UTF-8 without control characters,
/// with LF or CRLF line ends. Errors point at the byte (1-based line and byte column, as
/// yaml-cpp counts them).
void CheckSourceText(std::string_view text, const std::string& path, const std::string& kind) {
  if (text.size() > kMaxSpecBytes) {
    throw SpecError(SourceLoc{path, 1, 1}, "the " + kind + " is too large (" + std::to_string(text.size()) +
                                               " bytes; at most " + std::to_string(kMaxSpecBytes) +
                                               ")");
  }
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text.size();) {
    const auto loc = [&] {
      return SourceLoc{path, line, static_cast<int>(i - line_start) + 1};
    };
    char32_t cp = 0;
    const std::size_t len = Utf8Sequence(text, i, &cp);
    if (len == 0) {
      throw SpecError(loc(), "the " + kind + " is not valid UTF-8 (byte " +
                                 HexByte(static_cast<unsigned char>(text[i])) + ")");
    }
    if (cp == 0xfeff && i != 0) {
      throw SpecError(loc(), "byte order mark (U+FEFF) inside the " + kind);
    }
    if (IsYamlForbidden(cp)) {
      throw SpecError(loc(), "control character " +
                                 (len == 1 ? HexByte(static_cast<unsigned char>(cp))
                                           : "U+00" + HexByte(static_cast<unsigned char>(cp)).substr(2)) +
                                 " in the " + kind + " (YAML allows only tab, line feed and carriage "
                                 "return; write escapes such as \\n inside double quotes)");
    }
    if (cp == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n')) {
      throw SpecError(loc(), "carriage return without a line feed: the " + kind +
                                 " must use LF or CRLF line ends");
    }
    if (cp == '\n') {
      ++line;
      line_start = i + 1;
    }
    i += len;
  }
}

/// Free text that ends up in comments and string literals of the generated C++ and in LaTeX:
/// one line of printable characters, not ending in a backslash (which would continue a C++
/// comment onto the next line).
std::string CheckFreeText(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    char32_t cp = 0;
    const std::size_t len = Utf8Sequence(text, i, &cp);
    if (len == 0) return "is not valid UTF-8";
    if (cp == '\n' || cp == '\r' || cp == 0x85 || cp == 0x2028 || cp == 0x2029) {
      return "must be one line (it contains a line break)";
    }
    if (cp != '\t' && IsYamlForbidden(cp)) return "contains a control character";
    i += len;
  }
  const std::size_t last = text.find_last_not_of(" \t");
  if (last != std::string::npos && text[last] == '\\') return "must not end with a backslash";
  return "";
}

/// A TeX math fragment (latex: fields): free text with balanced braces and no unescaped
/// $ % # & (which would end math mode, comment out or break the surrounding formula).
std::string CheckLatex(const std::string& text) {
  if (std::string problem = CheckFreeText(text); !problem.empty()) return problem;
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\') {
      ++i;  // \{ \} \$ \% \# \& \\ are escapes
      continue;
    }
    if (c == '{') ++depth;
    if (c == '}' && --depth < 0) return "has an unbalanced '}'";
    if (c == '$' || c == '%' || c == '#' || c == '&') {
      return std::string("has an unescaped '") + c + "' (write \\" + c + ")";
    }
  }
  if (depth != 0) return "has an unbalanced '{'";
  return "";
}

// ---- expressions ------------------------------------------------------------------------------
//
// GiNaC evaluates numbers eagerly and exactly, so a short text such as 3^(10^9) would take minutes
// and gigabytes inside GiNaC's parser. The parser therefore sees every numeric literal as a
// placeholder symbol; the parsed tree is checked (node types, functions), and the exact literal
// values are substituted bottom-up with every power checked (exponent and size of the result)
// before GiNaC computes it.

/// Names the scan treats specially: name -> the error to report when it is used.
using ForbiddenNames = std::map<std::string, std::string>;

/// The scanned form of an expression.
struct PreparedExpression {
  /// For GiNaC: every literal and every occurrence of a name replaced by its own placeholder
  /// (kPlaceholderPrefix + k), so that nothing can cancel or evaluate while GiNaC parses (GiNaC
  /// leaks the node whose evaluation throws, e.g. 1/(m - m), inside its parser).
  std::string text;
  std::vector<GiNaC::ex> values;      ///< value of placeholder k: exact number, symbol or pi
  std::vector<std::string> original;  ///< its text in the expression
};

// Only function names and placeholders remain in the prepared text, so this cannot clash.
constexpr std::string_view kPlaceholderPrefix = "lit";

/// Reads the numeric literal starting at s[i] (a digit, or '.' before a digit), advances i, and
/// returns its exact value.
GiNaC::numeric ReadNumber(const std::string& s, std::size_t& i, const SourceLoc& loc) {
  const std::size_t n = s.size();
  const std::size_t start = i;
  std::size_t j = i;
  std::string int_digits;
  std::string frac_digits;
  while (j < n && IsDigit(s[j])) int_digits += s[j++];
  if (j < n && s[j] == '.') {
    ++j;
    while (j < n && IsDigit(s[j])) frac_digits += s[j++];
  }
  long exponent = 0;
  if (j < n && (s[j] == 'e' || s[j] == 'E')) {
    std::size_t k = j + 1;
    bool negative = false;
    if (k < n && (s[k] == '+' || s[k] == '-')) negative = s[k++] == '-';
    if (k < n && IsDigit(s[k])) {
      std::string exp_digits;
      while (k < n && IsDigit(s[k])) exp_digits += s[k++];
      exp_digits.erase(0, std::min(exp_digits.find_first_not_of('0'), exp_digits.size()));
      if (exp_digits.size() > kMaxExponentDigits) {
        throw SpecError(loc,
                        "numeric literal '" + s.substr(start, k - start) + "' is out of range");
      }
      exponent = exp_digits.empty() ? 0 : std::stol(exp_digits);
      if (negative) exponent = -exponent;
      j = k;
    }
  }
  if (j < n && (IsIdentChar(s[j]) || s[j] == '.')) {
    std::size_t k = j;
    while (k < n && (IsIdentChar(s[k]) || s[k] == '.')) ++k;
    throw SpecError(loc, "invalid numeric literal '" + s.substr(start, k - start) + "'");
  }
  i = j;

  std::string mantissa = int_digits + frac_digits;
  mantissa.erase(0, std::min(mantissa.find_first_not_of('0'), mantissa.size()));
  if (mantissa.empty()) return GiNaC::numeric(0);
  if (mantissa.size() > kMaxLiteralDigits) {
    throw SpecError(
        loc, "numeric literal '" + Excerpt(s.substr(start, j - start)) + "' has too many digits");
  }
  const long scale = exponent - static_cast<long>(frac_digits.size());
  if (scale > kMaxLiteralExponent || scale < -kMaxLiteralExponent) {
    throw SpecError(loc, "numeric literal '" + s.substr(start, j - start) + "' is out of range");
  }
  // The value is about 10^magnitude; the kernels compute in double (and float) precision.
  const long magnitude = scale + static_cast<long>(mantissa.size()) - 1;
  if (magnitude > kMaxLiteralMagnitude || magnitude < -kMaxLiteralMagnitude) {
    throw SpecError(loc, "numeric literal '" + Excerpt(s.substr(start, j - start)) +
                             "' is out of range (nonzero literals must lie between 1e-" +
                             std::to_string(kMaxLiteralMagnitude) + " and 1e" +
                             std::to_string(kMaxLiteralMagnitude) + " in magnitude)");
  }
  const GiNaC::numeric value(mantissa.c_str());
  const GiNaC::numeric ten_power = GiNaC::numeric(10).power(static_cast<int>(scale));
  return value * ten_power;
}

/// Scans `text`: checks characters, names and nesting, and replaces literals and names by
/// placeholders.
PreparedExpression PrepareExpression(const std::string& text,
                                     const std::map<std::string, GiNaC::ex>& symbols,
                                     const ForbiddenNames& forbidden, const SourceLoc& loc) {
  const std::size_t n = text.size();
  if (std::all_of(text.begin(), text.end(), IsSpace)) throw SpecError(loc, "empty expression");
  PreparedExpression out;
  out.text.reserve(n + 16);
  auto placeholder = [&](GiNaC::ex value, std::string original) {
    out.text += " " + std::string(kPlaceholderPrefix) + std::to_string(out.values.size()) + " ";
    out.values.push_back(std::move(value));
    out.original.push_back(std::move(original));
  };
  int depth = 0;
  int unary = 0;
  bool expect_operand = true;
  // Per nesting level: whether a '^' has been seen since the last + - * / (GiNaC's parser
  // rejects a^b^c with an internal message).
  std::vector<bool> after_power{false};
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (IsSpace(c)) {
      out.text += c;
      ++i;
    } else if (IsAsciiLetter(c) || c == '_') {
      std::size_t j = i;
      while (j < n && IsIdentChar(text[j])) ++j;
      const std::string name = text.substr(i, j - i);
      std::size_t k = j;
      while (k < n && IsSpace(text[k])) ++k;
      const bool call = k < n && text[k] == '(';
      const bool known = symbols.count(name) > 0 || name == "pi";
      if (call) {
        if (!Contains(kFunctions, name)) {
          if (known || forbidden.count(name) > 0) {
            throw SpecError(loc, "'" + name + "' is not a function");
          }
          throw SpecError(loc, "function '" + name + "' is not available; expressions may use " +
                                   Join(kFunctions, ", "));
        }
        // GiNaC 1.8's parser crashes on a call without arguments, e.g. cos().
        std::size_t arg = k + 1;
        while (arg < n && IsSpace(text[arg])) ++arg;
        if (arg < n && text[arg] == ')') {
          throw SpecError(loc, "function '" + name + "' needs an argument, e.g. " + name + "(x)");
        }
      } else if (!known) {
        if (auto it = forbidden.find(name); it != forbidden.end()) throw SpecError(loc, it->second);
        if (Contains(kFunctions, name)) {
          throw SpecError(loc, "'" + name + "' is a function; write " + name + "(...)");
        }
        std::string lower = name;
        for (char& ch : lower) ch = (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
        if (lower == "nan" || lower == "inf" || lower == "infinity") {
          throw SpecError(loc, "'" + name + "' is not a finite number; every value must be finite");
        }
        if (lower == "true" || lower == "false") {
          throw SpecError(loc, "'" + name + "' is a boolean, not a number or an expression");
        }
        throw SpecError(loc, "undefined name '" + Excerpt(name) + "'");
      }
      if (call) {
        out.text += name;
      } else if (name == "pi") {
        placeholder(GiNaC::Pi, name);
      } else {
        placeholder(symbols.at(name), name);
      }
      i = j;
      expect_operand = false;
    } else if (IsDigit(c) || (c == '.' && i + 1 < n && IsDigit(text[i + 1]))) {
      const std::size_t start = i;
      const GiNaC::numeric value = ReadNumber(text, i, loc);
      placeholder(value, text.substr(start, i - start));
      expect_operand = false;
    } else if (c == '(') {
      if (++depth > kMaxParenDepth) throw SpecError(loc, "expression is nested too deeply");
      after_power.push_back(false);
      out.text += c;
      ++i;
      expect_operand = true;
    } else if (c == ')') {
      --depth;
      if (after_power.size() > 1) after_power.pop_back();
      out.text += c;
      ++i;
      expect_operand = false;
    } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '^') {
      if (expect_operand && (c == '+' || c == '-') && ++unary > kMaxUnaryOperators) {
        throw SpecError(loc, "expression has too many unary signs");
      }
      if (c == '^') {
        if (after_power.back()) {
          throw SpecError(loc, "chained '^' in expression '" + Excerpt(text) +
                                   "': add parentheses, (a^b)^c or a^(b^c)");
        }
        after_power.back() = true;
      } else if (!expect_operand) {
        after_power.back() = false;
      }
      out.text += c;
      ++i;
      expect_operand = true;
    } else if (c == '.' && i + 1 < n && IsAsciiLetter(text[i + 1])) {
      std::size_t j = i + 1;
      while (j < n && IsIdentChar(text[j])) ++j;
      std::string lower = text.substr(i + 1, j - i - 1);
      for (char& ch : lower) ch = (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
      if (lower == "nan" || lower == "inf") {
        throw SpecError(loc, "'" + text.substr(i, j - i) +
                                 "' is not a finite number; every value must be finite");
      }
      throw SpecError(loc, "unexpected character '.' in expression '" + Excerpt(text) + "'");
    } else {
      throw SpecError(loc, "unexpected character " + DescribeChar(c) + " in expression '" +
                               Excerpt(text) + "'");
    }
  }
  return out;
}

/// Eigenvalues of a symmetric n x n matrix (row-major), by cyclic Jacobi rotations.
std::vector<double> SymmetricEigenvalues(std::vector<double> a, std::size_t n) {
  auto at = [&](std::size_t i, std::size_t j) -> double& { return a[i * n + j]; };
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0, diag = 0;
    for (std::size_t i = 0; i < n; ++i) {
      diag += at(i, i) * at(i, i);
      for (std::size_t j = i + 1; j < n; ++j) off += at(i, j) * at(i, j);
    }
    if (off <= 1e-30 * diag || off == 0) break;
    for (std::size_t p = 0; p < n; ++p) {
      for (std::size_t q = p + 1; q < n; ++q) {
        if (at(p, q) == 0) continue;
        const double theta = (at(q, q) - at(p, p)) / (2 * at(p, q));
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), sn = t * c;
        for (std::size_t k = 0; k < n; ++k) {  // A <- A J (columns p, q)
          const double akp = at(k, p), akq = at(k, q);
          at(k, p) = c * akp - sn * akq;
          at(k, q) = sn * akp + c * akq;
        }
        for (std::size_t k = 0; k < n; ++k) {  // A <- J^T A (rows p, q)
          const double apk = at(p, k), aqk = at(q, k);
          at(p, k) = c * apk - sn * aqk;
          at(q, k) = sn * apk + c * aqk;
        }
      }
    }
  }
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = at(i, i);
  return out;
}

std::string FormatExponent(const GiNaC::numeric& p) {
  try {
    return FormatNumber(p.to_double());
  } catch (const std::exception&) {
    return "(huge)";
  }
}

[[noreturn]] void ThrowExponentTooLarge(const GiNaC::numeric& p, const std::string& text,
                                        const SourceLoc& loc) {
  throw SpecError(loc, "exponent " + FormatExponent(p) + " in expression '" + Excerpt(text) +
                           "' is too large (at most " + std::to_string(kMaxExponent) +
                           " in magnitude)");
}

bool ExponentTooLarge(const GiNaC::numeric& p) {
  return !p.is_real() || GiNaC::abs(p) > GiNaC::numeric(kMaxExponent);
}

/// Only numbers, symbols, pi, + * ^ and the allowed functions may appear in a parsed expression.
void CheckExpressionTree(const GiNaC::ex& e, const std::string& text, const SourceLoc& loc) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    if (!e.info(GiNaC::info_flags::real)) {
      throw SpecError(loc, "expression '" + Excerpt(text) + "' is not real");
    }
    return;
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) return;
  if (GiNaC::is_a<GiNaC::constant>(e)) {
    if (e.is_equal(GiNaC::Pi)) return;
    throw SpecError(loc, "unsupported constant in expression '" + Excerpt(text) + "'");
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (!Contains(kFunctions, name)) {
      throw SpecError(loc, "function '" + name + "' is not available; expressions may use " +
                               Join(kFunctions, ", "));
    }
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    // Also after GiNaC merged exponents, e.g. (L^1000)^1000 = L^1000000.
    if (GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
        ExponentTooLarge(GiNaC::ex_to<GiNaC::numeric>(e.op(1)))) {
      ThrowExponentTooLarge(GiNaC::ex_to<GiNaC::numeric>(e.op(1)), text, loc);
    }
  } else if (!GiNaC::is_a<GiNaC::add>(e) && !GiNaC::is_a<GiNaC::mul>(e)) {
    throw SpecError(loc, "unsupported expression '" + Excerpt(text) + "'");
  }
  for (std::size_t k = 0; k < e.nops(); ++k) CheckExpressionTree(e.op(k), text, loc);
}

/// Substitutes the placeholder values into a placeholder tree, bottom-up. Before GiNaC builds a
/// node it refuses every power that would be too expensive to compute exactly and every node
/// whose evaluation would throw (0^-k, 0^0, log(0), tan at a pole): GiNaC does not free a node
/// whose evaluation throws.
class LiteralSubstituter : public GiNaC::map_function {
 public:
  LiteralSubstituter(const GiNaC::exmap& literals, const std::string& text, const SourceLoc& loc)
      : literals_(literals), text_(text), loc_(loc) {}

  GiNaC::ex operator()(const GiNaC::ex& e) override {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto it = literals_.find(e);
      return it == literals_.end() ? e : it->second;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const GiNaC::ex base = (*this)(e.op(0));
      const GiNaC::ex exponent = (*this)(e.op(1));
      CheckPower(base, exponent);
      return GiNaC::pow(base, exponent);
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
      const auto& f = GiNaC::ex_to<GiNaC::function>(e);
      GiNaC::exvector args;
      for (std::size_t k = 0; k < e.nops(); ++k) args.push_back((*this)(e.op(k)));
      CheckFunction(f.get_name(), args);
      return GiNaC::function(f.get_serial(), args);
    }
    return e.map(*this);
  }

 private:
  void CheckFunction(const std::string& name, const GiNaC::exvector& args) const {
    if (args.size() != 1) return;
    if (name == "log" && args[0].is_zero()) {
      throw SpecError(loc_, "expression '" + Excerpt(text_) + "' is singular (log(0))");
    }
    if (name == "tan") {  // a pole at odd multiples of pi/2
      const GiNaC::ex q = args[0] / GiNaC::Pi;
      if (GiNaC::is_a<GiNaC::numeric>(q) && GiNaC::ex_to<GiNaC::numeric>(q).is_rational()) {
        const GiNaC::numeric twice = GiNaC::ex_to<GiNaC::numeric>(q) * 2;
        if (twice.is_odd()) {
          throw SpecError(loc_, "expression '" + Excerpt(text_) +
                                    "' is singular (tan at an odd multiple of pi/2)");
        }
      }
    }
  }

  static double Bits(const GiNaC::numeric& n) {
    if (!n.is_rational()) return 64;
    return static_cast<double>(n.numer().int_length() + n.denom().int_length()) + 2;
  }

  void CheckPower(const GiNaC::ex& base, const GiNaC::ex& exponent) const {
    if (!GiNaC::is_a<GiNaC::numeric>(exponent)) return;  // symbolic: never expanded
    const auto& p = GiNaC::ex_to<GiNaC::numeric>(exponent);
    if (base.is_zero() && !(p.is_real() && p.is_positive())) {
      if (p.is_zero()) throw SpecError(loc_, "0^0 is undefined in expression '" + Excerpt(text_) + "'");
      throw SpecError(loc_, "division by zero in expression '" + Excerpt(text_) + "'");
    }
    if (ExponentTooLarge(p)) ThrowExponentTooLarge(p, text_, loc_);
    if (!GiNaC::is_a<GiNaC::numeric>(base)) return;
    const double bits =
        Bits(GiNaC::ex_to<GiNaC::numeric>(base)) * (std::floor(std::abs(p.to_double())) + 1);
    if (bits > kMaxExactBits) {
      throw SpecError(
          loc_, "expression '" + Excerpt(text_) + "' has a number too large to compute exactly");
    }
  }

  const GiNaC::exmap& literals_;
  const std::string& text_;
  const SourceLoc& loc_;
};

/// A value far outside the double range (Evaluate reports it as not finite).
struct NotFinite : std::domain_error {
  NotFinite() : std::domain_error("its value is too large") {}
};

/// The value of `e` with every symbol given by `at` (numbers), in CLN floats. Computed on
/// GiNaC::numeric values (no GiNaC nodes are built, so a pole or an overflow throws without
/// leaking, unlike subs() + evalf()). Throws NotFinite, std::domain_error or CLN's exceptions.
GiNaC::numeric NumericValue(const GiNaC::ex& e, const GiNaC::exmap& at) {
  using GiNaC::numeric;
  // exp(1e15) is still a CLN long float (binary exponents are 64-bit) and cheap; beyond, CLN
  // tries to allocate petabytes (exp(exp(exp(100)))). Both are far outside the double range.
  constexpr double kMaxExpArgument = 1e15;
  if (GiNaC::is_a<numeric>(e)) return GiNaC::ex_to<numeric>(e.evalf());
  if (GiNaC::is_a<GiNaC::constant>(e)) return GiNaC::ex_to<numeric>(e.evalf());
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto it = at.find(e);
    if (it == at.end() || !GiNaC::is_a<numeric>(it->second)) throw std::domain_error("not a number");
    return GiNaC::ex_to<numeric>(it->second);
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    numeric sum = 0;
    for (std::size_t k = 0; k < e.nops(); ++k) sum = sum + NumericValue(e.op(k), at);
    return sum;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    numeric product = 1;
    for (std::size_t k = 0; k < e.nops(); ++k) product = product * NumericValue(e.op(k), at);
    return product;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const numeric base = NumericValue(e.op(0), at);
    // A rational exponent stays exact: (-0.84)^(-1) is real, (-0.84)^(-1.0) in CLN is complex.
    const numeric exponent = GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_rational()
                                 ? GiNaC::ex_to<numeric>(e.op(1))
                                 : NumericValue(e.op(1), at);
    if (base.is_zero()) {
      if (!(exponent.is_real() && exponent.is_positive())) {
        throw std::domain_error(exponent.is_zero() ? "0^0 is undefined" : "division by zero");
      }
      return 0;
    }
    // |base^exponent| = exp(Re(exponent log base)): far outside the double range CLN would need
    // absurd amounts of memory (it tries to allocate petabytes for exp(exp(exp(100)))).
    const numeric growth = (exponent * GiNaC::log(GiNaC::abs(base))).real();
    if (growth > kMaxExpArgument) throw NotFinite();
    if (growth < -kMaxExpArgument) return 0;
    return base.power(exponent);
  }
  if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    const numeric x = NumericValue(e.op(0), at);
    // sin(1e4000) would need thousands of digits of pi for the argument reduction.
    if (GiNaC::abs(x) > numeric(1e300)) throw std::domain_error("its argument is too large");
    if (name == "sin") return GiNaC::sin(x);
    if (name == "cos") return GiNaC::cos(x);
    if (name == "tan") return GiNaC::tan(x);
    if (name == "exp") {
      if (x.real() > kMaxExpArgument) throw NotFinite();
      if (x.real() < -kMaxExpArgument) return 0;
      return GiNaC::exp(x);
    }
    if (name == "sqrt") return GiNaC::sqrt(x);
    if (name == "log") {
      if (x.is_zero()) throw std::domain_error("log(0)");
      return GiNaC::log(x);
    }
  }
  throw std::domain_error("unsupported expression");
}

/// A bound on the polynomial degree of `e` in its symbols (a non-polynomial part, such as sin(L)
/// or L^m, counts as one atom); `worst` becomes the largest degree of any subexpression.
long DegreeBound(const GiNaC::ex& e, long* worst) {
  constexpr long kCap = 1L << 30;
  long d = 0;
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) {
    d = 0;
  } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
    d = 1;
  } else if (GiNaC::is_a<GiNaC::add>(e)) {
    for (std::size_t k = 0; k < e.nops(); ++k) d = std::max(d, DegreeBound(e.op(k), worst));
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    for (std::size_t k = 0; k < e.nops(); ++k) d = std::min(kCap, d + DegreeBound(e.op(k), worst));
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    const long base = DegreeBound(e.op(0), worst);
    const long exponent = DegreeBound(e.op(1), worst);
    if (GiNaC::is_a<GiNaC::numeric>(e.op(1)) && GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_rational()) {
      const double p = std::ceil(std::abs(GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double()));
      d = static_cast<long>(std::min(static_cast<double>(kCap), p * static_cast<double>(base)));
    } else {
      d = (base > 0 || exponent > 0) ? 1 : 0;
    }
  } else {  // a function: one atom
    for (std::size_t k = 0; k < e.nops(); ++k) d = std::max(d, DegreeBound(e.op(k), worst) > 0 ? 1L : 0L);
  }
  *worst = std::max(*worst, d);
  return d;
}

void CollectSymbols(const GiNaC::ex& e, std::set<GiNaC::ex, GiNaC::ex_is_less>* out) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    out->insert(e);
    return;
  }
  for (std::size_t k = 0; k < e.nops(); ++k) CollectSymbols(e.op(k), out);
}

/// Bounds what the symbolic derivation has to work with (see kMaxDegree).
void CheckExpressionSize(const GiNaC::ex& e, const std::string& text, const SourceLoc& loc) {
  long worst = 0;
  DegreeBound(e, &worst);
  if (worst > kMaxDegree) {
    throw SpecError(loc, "expression '" + Excerpt(text) + "' has degree " +
                             (worst >= (1L << 30) ? std::string("> 1e9") : std::to_string(worst)) +
                             " in its variables; at most " + std::to_string(kMaxDegree) +
                             " is supported (high powers make the symbolic derivation intractable)");
  }
  std::set<GiNaC::ex, GiNaC::ex_is_less> symbols;
  CollectSymbols(e, &symbols);
  if (symbols.size() > kMaxExpressionParameters) {
    throw SpecError(loc, "expression '" + Excerpt(text) + "' uses " +
                             std::to_string(symbols.size()) + " distinct names; at most " +
                             std::to_string(kMaxExpressionParameters) + " are supported");
  }
}

GiNaC::ex ParseExpressionImpl(const std::string& text,
                              const std::map<std::string, GiNaC::ex>& symbols,
                              const ForbiddenNames& forbidden, const SourceLoc& loc) {
  const PreparedExpression prepared = PrepareExpression(text, symbols, forbidden, loc);
  GiNaC::symtab table;
  GiNaC::exmap literals;
  for (std::size_t k = 0; k < prepared.values.size(); ++k) {
    const std::string name = std::string(kPlaceholderPrefix) + std::to_string(k);
    const GiNaC::symbol placeholder(name);
    table.emplace(name, placeholder);
    literals.emplace(placeholder, prepared.values[k]);
  }
  // GiNaC's messages name placeholders: put the original text back (longest index first).
  auto restore = [&](std::string msg) {
    for (std::size_t k = prepared.values.size(); k-- > 0;) {
      const std::string name = std::string(kPlaceholderPrefix) + std::to_string(k);
      for (std::size_t at = msg.find(name); at != std::string::npos; at = msg.find(name, at)) {
        const std::string& original = prepared.original[k];
        msg.replace(at, name.size(), original);
        at += original.size();
      }
    }
    return msg;
  };
  GiNaC::ex value;
  try {
    GiNaC::parser reader(table, /*strict=*/true);
    const GiNaC::ex tree = reader(prepared.text);
    CheckExpressionTree(tree, text, loc);
    LiteralSubstituter substitute(literals, text, loc);
    value = substitute(tree);
  } catch (const SpecError&) {
    throw;
  } catch (const GiNaC::parse_error& e) {
    throw SpecError(loc, "syntax error in expression '" + Excerpt(text) +
                             "': " + Excerpt(restore(CleanGinacMessage(e.what()))));
  } catch (const GiNaC::pole_error& e) {
    const std::string what = e.what();
    if (what.find("division by zero") != std::string::npos) {
      throw SpecError(loc, "division by zero in expression '" + Excerpt(text) + "'");
    }
    throw SpecError(loc,
                    "expression '" + Excerpt(text) + "' is singular (" + FirstLine(what) + ")");
  } catch (const std::exception& e) {
    throw SpecError(loc, "invalid expression '" + Excerpt(text) + "': " + FirstLine(e.what()));
  }
  CheckExpressionTree(value, text, loc);
  CheckExpressionSize(value, text, loc);
  return value;
}

// ---- YAML helpers -----------------------------------------------------------------------------

const char* TypeName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "scalar";
    case YAML::NodeType::Sequence:
      return "list";
    case YAML::NodeType::Map:
      return "map";
    case YAML::NodeType::Undefined:
      break;
  }
  return "undefined value";
}

std::string WithArticle(const char* type_name) {
  const std::string t = type_name;
  if (t == "null") return "null";
  return (t == "undefined value" ? "an " : "a ") + t;
}

/// One key/value pair of a YAML map.
struct Entry {
  std::string key;
  YAML::Node value;
  SourceLoc key_loc;
  SourceLoc value_loc;  ///< the key's position when the value is empty (null)
};

class SpecReader;

/// A YAML map whose keys have been checked: scalars, unique, and from an allowed set.
class MapView {
 public:
  MapView(const SpecReader& reader, const YAML::Node& node, SourceLoc loc, std::string context,
          const std::vector<std::string_view>& allowed);

  const Entry* Find(std::string_view key) const {
    for (const Entry& e : entries_) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }

  const Entry& Require(std::string_view key) const {
    const Entry* e = Find(key);
    if (e == nullptr) {
      throw SpecError(loc_, "missing required key '" + std::string(key) + "' in " + context_);
    }
    return *e;
  }

  void set_context(std::string context) { context_ = std::move(context); }
  const SourceLoc& loc() const { return loc_; }

 private:
  std::vector<Entry> entries_;
  SourceLoc loc_;
  std::string context_;
};

class SpecReader {
 public:
  explicit SpecReader(std::string path) : path_(std::move(path)) {}

  void Read(const YAML::Node& root, ModelSpec& spec);

  SourceLoc LocOf(const YAML::Mark& mark) const {
    if (mark.line < 0) return SourceLoc{path_, 0, 0};
    return SourceLoc{path_, mark.line + 1, mark.column + 1};
  }

  SourceLoc Loc(const YAML::Node& node, const SourceLoc& fallback) const {
    SourceLoc loc = LocOf(node.Mark());
    return loc.line > 0 ? loc : fallback;
  }

 private:
  void ReadParameter(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec);
  void ReadJoint(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec);
  void ReadLink(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec);
  void ReadBodyFrame(const Entry& entry, ModelSpec& spec);
  void ReadLagrangian(const Entry& entry, ModelSpec& spec);
  void CheckSemidefinite(const BodyLagrangian& lag, const SourceLoc& loc) const;

  MapView ViewMap(const YAML::Node& node, const SourceLoc& loc, const std::string& what,
                  std::string context, const std::vector<std::string_view>& allowed) const {
    if (!node.IsMap()) {
      throw SpecError(loc, what + " must be a map, not " + WithArticle(TypeName(node)));
    }
    return MapView(*this, node, loc, std::move(context), allowed);
  }

  const YAML::Node& RequireList(const Entry& entry) const {
    if (!entry.value.IsSequence()) {
      throw SpecError(entry.value_loc, "'" + entry.key + "' must be a list, not " +
                                           WithArticle(TypeName(entry.value)));
    }
    return entry.value;
  }

  std::string ReadString(const Entry& entry) const {
    if (!entry.value.IsScalar()) {
      throw SpecError(entry.value_loc, "'" + entry.key + "' must be a string, not " +
                                           WithArticle(TypeName(entry.value)));
    }
    return entry.value.Scalar();
  }

  /// A one-line text field (description, unit, latex) that the emitters copy into C++ comments,
  /// string literals and LaTeX.
  std::string ReadText(const Entry& entry, bool latex = false) const {
    std::string text = ReadString(entry);
    // A block scalar's final line break (description: >) is not part of the text.
    text.erase(text.find_last_not_of("\r\n") + 1);
    const std::string problem = latex ? CheckLatex(text) : CheckFreeText(text);
    if (!problem.empty()) throw SpecError(entry.value_loc, "'" + entry.key + "' " + problem);
    return text;
  }

  /// An identifier; `symbol` names (parameters, shape variables) must also not be reserved.
  std::string ReadName(const Entry& entry, bool symbol) const {
    const std::string name = ReadString(entry);
    if (!HasIdentifierSyntax(name)) {
      throw SpecError(entry.value_loc,
                      "invalid name '" + Excerpt(name) +
                          "': a name must start with a letter and contain only letters, digits "
                          "and '_'");
    }
    if (name.size() > kMaxNameLength) {
      throw SpecError(entry.value_loc, "invalid name '" + Excerpt(name) + "': it has " +
                                           std::to_string(name.size()) + " characters, at most " +
                                           std::to_string(kMaxNameLength) + " are allowed");
    }
    if (IsCppKeyword(name)) {
      throw SpecError(entry.value_loc, "invalid name '" + name + "': it is a C++ keyword");
    }
    if (name.find("__") != std::string::npos) {
      throw SpecError(entry.value_loc, "invalid name '" + name +
                                           "': names containing '__' are reserved in C++");
    }
    const bool macro_prefix = std::any_of(kMacroPrefixes.begin(), kMacroPrefixes.end(),
                                          [&](std::string_view p) { return name.rfind(p, 0) == 0; });
    if (Contains(kMacroNames, name) || macro_prefix) {
      throw SpecError(entry.value_loc, "invalid name '" + name +
                                           "': it is (or looks like) a C/C++ library macro, which "
                                           "the generated code cannot use");
    }
    if (symbol && IsReservedName(name)) {
      throw SpecError(entry.value_loc, "invalid name '" + name + "': it is reserved (" +
                                           Join(kReservedNames, " ") + " are reserved)");
    }
    return name;
  }

  /// Adds a parameter or shape variable to the shared namespace.
  void Declare(const std::string& name, const std::string& kind, const SourceLoc& loc) {
    auto [it, inserted] = declared_.emplace(name, std::make_pair(kind, loc));
    if (!inserted) {
      throw SpecError(loc, "duplicate name '" + name + "': already declared as " +
                               it->second.first + " at line " +
                               std::to_string(it->second.second.line));
    }
  }

  SpecExpr ReadExpr(const YAML::Node& node, const SourceLoc& loc, const std::string& what,
                    const std::string& field, bool allow_shape) const {
    if (!node.IsScalar()) {
      throw SpecError(loc, what + " must be an expression, not " + WithArticle(TypeName(node)));
    }
    SpecExpr out;
    out.text = node.Scalar();
    out.loc = loc;
    if (allow_shape) {
      out.value = ParseExpressionImpl(out.text, all_symbols_, {}, loc);
    } else {
      ForbiddenNames forbidden;
      for (const std::string& s : shape_names_) {
        forbidden[s] =
            "'" + s + "' is a shape variable; " + field + " may depend on parameters only";
      }
      out.value = ParseExpressionImpl(out.text, param_symbols_, forbidden, loc);
    }
    return out;
  }

  SpecExpr ReadExpr(const Entry& entry, const std::string& field, bool allow_shape) const {
    return ReadExpr(entry.value, entry.value_loc, "'" + entry.key + "'", field, allow_shape);
  }

  static SpecExpr DefaultExpr(const SourceLoc& loc) {
    SpecExpr out;
    out.text = "0";
    out.value = 0;
    out.loc = loc;
    return out;
  }

  /// The value of a parameter-only expression at the default parameters; finite and real.
  /// Floating-point (CLN long floats) rather than exact: exact substitution of a symbolic exponent
  /// such as L^(1/m^8) could produce numbers with billions of digits.
  GiNaC::numeric Evaluate(const SpecExpr& e, const std::string& what) const {
    GiNaC::numeric num;
    try {
      num = NumericValue(e.value, defaults_);
    } catch (const NotFinite&) {
      throw SpecError(e.loc, what + " is not finite at the default parameters");
    } catch (const std::bad_alloc&) {
      throw SpecError(e.loc, what + " cannot be evaluated at the default parameters (its value "
                                    "is too large)");
    } catch (const std::exception& ex) {
      std::string why = FirstLine(ex.what());
      if (why.find("virtual memory") != std::string::npos ||
          why.find("overflow") != std::string::npos) {
        why = "its value is too large";
      }
      throw SpecError(e.loc, what + " cannot be evaluated at the default parameters (" + why + ")");
    }
    if (!num.is_real()) {
      throw SpecError(e.loc, what + " is not real at the default parameters");
    }
    double d = 0;
    try {
      d = num.to_double();
    } catch (const std::exception&) {
      d = std::numeric_limits<double>::infinity();
    }
    if (!std::isfinite(d)) {
      throw SpecError(e.loc, what + " is not finite at the default parameters");
    }
    if (!num.is_zero() && !(std::abs(d) >= std::numeric_limits<double>::min())) {
      throw SpecError(e.loc, what + " evaluates to " + FormatValue(num) +
                                 " at the default parameters, below the double-precision range");
    }
    return num;
  }

  static std::string FormatValue(const GiNaC::numeric& num) {
    const double d = num.to_double();
    if (d != 0 || num.is_zero()) return FormatNumber(d);
    std::ostringstream os;  // below the double range: print the long float
    os << num;
    return os.str();
  }

  void CheckPositive(const SpecExpr& e, const std::string& what) const {
    const GiNaC::numeric v = Evaluate(e, what);
    if (!v.is_positive()) {
      throw SpecError(e.loc, what + " evaluates to " + FormatValue(v) +
                                 " at the default parameters; it must be > 0");
    }
  }

  void CheckNonnegative(const SpecExpr& e, const std::string& what) const {
    const GiNaC::numeric v = Evaluate(e, what);
    if (v.is_negative()) {
      throw SpecError(e.loc, what + " evaluates to " + FormatValue(v) +
                                 " at the default parameters; it must be >= 0");
    }
  }

  bool DependsOnShape(const GiNaC::ex& e) const {
    return std::any_of(shape_symbols_.begin(), shape_symbols_.end(),
                       [&](const GiNaC::ex& s) { return e.has(s); });
  }

  std::string path_;
  std::map<std::string, GiNaC::ex> param_symbols_;
  std::map<std::string, GiNaC::ex> all_symbols_;  // parameters and shape variables
  std::map<std::string, std::pair<std::string, SourceLoc>> declared_;  // name -> (kind, loc)
  std::vector<std::string> shape_names_;
  std::vector<GiNaC::ex> shape_symbols_;
  std::map<std::string, SourceLoc> link_names_;
  GiNaC::exmap defaults_;  // parameter symbol -> default, as a (long) float
};

MapView::MapView(const SpecReader& reader, const YAML::Node& node, SourceLoc loc,
                 std::string context, const std::vector<std::string_view>& allowed)
    : loc_(std::move(loc)), context_(std::move(context)) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    const SourceLoc key_loc = reader.Loc(key, loc_);
    if (!key.IsScalar()) {
      throw SpecError(key_loc,
                      "keys in " + context_ + " must be names, not " + WithArticle(TypeName(key)));
    }
    const std::string name = key.Scalar();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      throw SpecError(key_loc, "unknown key '" + Excerpt(name) + "' in " + context_ +
                                   "; expected one of: " + Join(allowed, ", "));
    }
    if (const Entry* first = Find(name)) {
      throw SpecError(key_loc, "duplicate key '" + name + "' in " + context_ + " (first at line " +
                                   std::to_string(first->key_loc.line) + ")");
    }
    entries_.push_back(
        Entry{name, value, key_loc, value.IsNull() ? key_loc : reader.Loc(value, key_loc)});
  }
}

/// A parameter default: a finite number. Returns the double and sets `exact` to its exact value.
double ReadDefault(const Entry& entry, const std::string& context, GiNaC::ex& exact) {
  if (!entry.value.IsScalar()) {
    throw SpecError(entry.value_loc, context + ": default must be a number, not " +
                                         WithArticle(TypeName(entry.value)));
  }
  const std::string text = entry.value.Scalar();
  std::string lower;
  for (char c : text) lower += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  std::string_view body = lower;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) body.remove_prefix(1);
  if (body == ".inf" || body == "inf" || body == "infinity" || body == ".nan" || body == "nan") {
    throw SpecError(entry.value_loc,
                    context + ": default must be a finite number, got '" + text + "'");
  }
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (ec == std::errc::result_out_of_range) {
    throw SpecError(entry.value_loc,
                    context + ": default '" + text + "' is out of range for a double");
  }
  if (ec != std::errc() || ptr != end || digits.empty()) {
    throw SpecError(entry.value_loc,
                    context + ": default must be a number, got '" + Excerpt(text) + "'");
  }
  if (!std::isfinite(value)) {
    throw SpecError(entry.value_loc,
                    context + ": default must be a finite number, got '" + text + "'");
  }
  if (value != 0 && std::abs(value) < std::numeric_limits<double>::min()) {
    throw SpecError(entry.value_loc, context + ": default '" + Excerpt(text) +
                                         "' is below the normal double range (subnormal)");
  }
  try {
    exact = ParseExpressionImpl(text, {}, {}, entry.value_loc);
    if (!GiNaC::is_a<GiNaC::numeric>(exact)) exact = GiNaC::numeric(value);
  } catch (const std::exception&) {
    exact = GiNaC::numeric(value);
  }
  return value;
}

void SpecReader::Read(const YAML::Node& root, ModelSpec& spec) {
  const SourceLoc root_loc = Loc(root, SourceLoc{path_, 1, 1});
  spec.loc = root_loc;
  if (!root.IsMap()) {
    throw SpecError(root_loc,
                    "the spec must be a map with keys model, links, joints and body_frame, not " +
                        WithArticle(TypeName(root)));
  }
  const MapView top(
      *this, root, root_loc, "model spec",
      {"model", "description", "parameters", "links", "joints", "body_frame", "lagrangian"});
  const Entry& model = top.Require("model");
  const Entry& links = top.Require("links");
  const Entry& joints = top.Require("joints");
  const Entry& body = top.Require("body_frame");

  spec.name = ReadName(model, /*symbol=*/false);
  if (Contains(kReservedModelNames, spec.name)) {
    throw SpecError(model.value_loc, "invalid model name '" + spec.name +
                                         "': the generated namespace locogen::models::" +
                                         spec.name + " and the CMake target locogen::" +
                                         spec.name + " would clash (" +
                                         Join(kReservedModelNames, " ") + " are reserved)");
  }
  if (const Entry* e = top.Find("description")) spec.description = ReadText(*e);
  spec.links_loc = links.key_loc;

  if (const Entry* e = top.Find("parameters")) {
    if (RequireList(*e).size() > kMaxParameters) {
      throw SpecError(e->key_loc, "too many parameters (" + std::to_string(e->value.size()) +
                                      "); at most " + std::to_string(kMaxParameters) +
                                      " are supported");
    }
    for (const YAML::Node& item : RequireList(*e)) {
      const SourceLoc loc = Loc(item, e->value_loc);
      if (!item.IsMap()) {
        throw SpecError(
            loc, "each entry of 'parameters' must be a map, not " + WithArticle(TypeName(item)));
      }
      ReadParameter(item, loc, spec);
    }
  }

  const YAML::Node& link_list = RequireList(links);
  const auto num_links = static_cast<int>(link_list.size());
  if (num_links < kMinLinks) {
    throw SpecError(links.key_loc, "too few links (" + std::to_string(num_links) + "); at least " +
                                       std::to_string(kMinLinks) + " are needed");
  }
  if (num_links > kMaxLinks) {
    throw SpecError(links.key_loc, "too many links (" + std::to_string(num_links) + "); at most " +
                                       std::to_string(kMaxLinks) + " are supported");
  }
  if (RequireList(joints).size() > static_cast<std::size_t>(kMaxLinks - 1)) {
    throw SpecError(joints.key_loc, "too many joints (" + std::to_string(joints.value.size()) +
                                        "); at most " + std::to_string(kMaxLinks - 1) +
                                        " are supported (" + std::to_string(kMaxLinks) +
                                        " links)");
  }
  for (const YAML::Node& item : RequireList(joints)) {
    const SourceLoc loc = Loc(item, joints.value_loc);
    if (!item.IsMap()) {
      throw SpecError(loc,
                      "each entry of 'joints' must be a map, not " + WithArticle(TypeName(item)));
    }
    ReadJoint(item, loc, spec);
  }

  for (const YAML::Node& item : link_list) {
    const SourceLoc loc = Loc(item, links.value_loc);
    if (!item.IsMap()) {
      throw SpecError(loc,
                      "each entry of 'links' must be a map, not " + WithArticle(TypeName(item)));
    }
    ReadLink(item, loc, spec);
  }
  if (spec.joints.size() != spec.links.size() - 1) {
    throw SpecError(joints.key_loc, "expected " + std::to_string(spec.links.size() - 1) +
                                        " joints for " + std::to_string(spec.links.size()) +
                                        " links, found " + std::to_string(spec.joints.size()));
  }

  ReadBodyFrame(body, spec);
  if (const Entry* e = top.Find("lagrangian")) ReadLagrangian(*e, spec);
}

void SpecReader::ReadParameter(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec) {
  MapView m = ViewMap(node, loc, "a parameter", "parameter",
                      {"name", "default", "unit", "description", "domain", "latex"});
  Parameter p;
  p.loc = loc;
  const Entry& name = m.Require("name");
  p.name = ReadName(name, /*symbol=*/true);
  if (Contains(kReservedParameterNames, p.name)) {
    throw SpecError(name.value_loc, "invalid name '" + p.name +
                                        "': it is used by the generated Params struct (" +
                                        Join(kReservedParameterNames, " ") + " are reserved)");
  }
  const std::string context = "parameter '" + p.name + "'";
  m.set_context(context);
  Declare(p.name, "a parameter", name.value_loc);
  const Entry& def = m.Require("default");

  if (const Entry* e = m.Find("domain")) {
    const std::string domain = ReadString(*e);
    if (domain == "positive") {
      p.domain = ParamDomain::kPositive;
    } else if (domain == "nonnegative") {
      p.domain = ParamDomain::kNonnegative;
    } else if (domain == "real") {
      p.domain = ParamDomain::kReal;
    } else {
      throw SpecError(e->value_loc, context + ": unknown domain '" + Excerpt(domain) +
                                        "'; expected one of: positive, nonnegative, real");
    }
  }
  GiNaC::ex exact;
  p.default_value = ReadDefault(def, context, exact);
  const std::string shown = def.value.Scalar();
  if (p.domain == ParamDomain::kPositive && !(p.default_value > 0)) {
    throw SpecError(def.value_loc, context + ": default " + shown +
                                       " is outside the domain 'positive'; it must be > 0");
  }
  if (p.domain == ParamDomain::kNonnegative && !(p.default_value >= 0)) {
    throw SpecError(def.value_loc, context + ": default " + shown +
                                       " is outside the domain 'nonnegative'; it must be >= 0");
  }
  if (const Entry* e = m.Find("unit")) p.unit = ReadText(*e);
  if (const Entry* e = m.Find("description")) p.description = ReadText(*e);
  p.latex = DefaultLatexName(p.name);
  if (const Entry* e = m.Find("latex")) p.latex = ReadText(*e, /*latex=*/true);

  if (p.domain == ParamDomain::kPositive) {
    p.symbol = GiNaC::possymbol(p.name, p.latex);
  } else {
    p.symbol = GiNaC::realsymbol(p.name, p.latex);
  }
  param_symbols_[p.name] = p.symbol;
  all_symbols_[p.name] = p.symbol;
  defaults_[p.symbol] = exact.evalf();
  spec.parameters.push_back(std::move(p));
}

void SpecReader::ReadJoint(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec) {
  MapView m = ViewMap(node, loc, "a joint", "joint", {"name", "sign", "latex"});
  Joint j;
  j.loc = loc;
  const Entry& name = m.Require("name");
  j.name = ReadName(name, /*symbol=*/true);
  const std::string context = "joint '" + j.name + "'";
  m.set_context(context);
  Declare(j.name, "a shape variable", name.value_loc);
  if (const Entry* e = m.Find("sign")) {
    const std::string sign = e->value.IsScalar() ? e->value.Scalar() : std::string();
    if (sign == "1" || sign == "+1") {
      j.sign = 1;
    } else if (sign == "-1") {
      j.sign = -1;
    } else {
      const std::string got =
          e->value.IsScalar() ? "'" + Excerpt(sign) + "'" : WithArticle(TypeName(e->value));
      throw SpecError(e->value_loc, context + ": sign must be 1 or -1, got " + got);
    }
  }
  j.latex = DefaultLatexName(j.name);
  if (const Entry* e = m.Find("latex")) j.latex = ReadText(*e, /*latex=*/true);
  j.symbol = GiNaC::realsymbol(j.name, j.latex);
  all_symbols_[j.name] = j.symbol;
  shape_names_.push_back(j.name);
  shape_symbols_.push_back(j.symbol);
  spec.joints.push_back(std::move(j));
}

void SpecReader::ReadLink(const YAML::Node& node, const SourceLoc& loc, ModelSpec& spec) {
  MapView m =
      ViewMap(node, loc, "a link", "link", {"name", "length", "mass", "inertia", "com", "wheel"});
  Link link;
  link.loc = loc;
  const Entry& name = m.Require("name");
  link.name = ReadName(name, /*symbol=*/false);
  if (auto [it, inserted] = link_names_.emplace(link.name, name.value_loc); !inserted) {
    throw SpecError(name.value_loc, "duplicate link name '" + link.name +
                                        "' (first declared at line " +
                                        std::to_string(it->second.line) + ")");
  }
  const std::string context = "link '" + link.name + "'";
  m.set_context(context);

  link.length = ReadExpr(m.Require("length"), "length", false);
  CheckPositive(link.length, context + ": length");

  const Entry* mass = m.Find("mass");
  link.mass = mass != nullptr ? ReadExpr(*mass, "mass", false) : DefaultExpr(loc);
  CheckNonnegative(link.mass, context + ": mass");
  const Entry* inertia = m.Find("inertia");
  link.inertia = inertia != nullptr ? ReadExpr(*inertia, "inertia", false) : DefaultExpr(loc);
  CheckNonnegative(link.inertia, context + ": inertia");
  const Entry* com = m.Find("com");
  link.com = com != nullptr ? ReadExpr(*com, "com", false) : DefaultExpr(loc);
  Evaluate(link.com, context + ": com");

  if (const Entry* w = m.Find("wheel")) {
    if (!w->value.IsMap()) {
      throw SpecError(w->value_loc,
                      "'wheel' must be a map (write 'wheel: {}' for a wheel with "
                      "the default placement), not " +
                          WithArticle(TypeName(w->value)));
    }
    const MapView wm(*this, w->value, w->value_loc, "the wheel of " + context,
                     {"position", "lateral", "axle_angle"});
    Wheel wheel;
    wheel.loc = w->value_loc;
    const std::pair<const char*, SpecExpr*> fields[] = {{"position", &wheel.position},
                                                        {"lateral", &wheel.lateral},
                                                        {"axle_angle", &wheel.axle_angle}};
    for (const auto& [key, target] : fields) {
      const Entry* e = wm.Find(key);
      *target =
          e != nullptr ? ReadExpr(*e, std::string("wheel ") + key, false) : DefaultExpr(wheel.loc);
      Evaluate(*target, context + ": wheel " + key);
    }
    link.wheel = std::move(wheel);
  }
  spec.links.push_back(std::move(link));
}

void SpecReader::ReadBodyFrame(const Entry& entry, ModelSpec& spec) {
  const MapView m =
      ViewMap(entry.value, entry.value_loc, "'body_frame'", "body_frame", {"link", "position"});
  BodyFrame& body = spec.body;
  body.loc = entry.value_loc;
  const Entry& link = m.Require("link");
  const std::string name = ReadString(link);
  auto it = std::find_if(spec.links.begin(), spec.links.end(),
                         [&](const Link& l) { return l.name == name; });
  if (it == spec.links.end()) {
    std::vector<std::string> names;
    for (const Link& l : spec.links) names.push_back(l.name);
    throw SpecError(link.value_loc,
                    "body_frame link '" + Excerpt(name) +
                        "' is not a link of the model (links: " + Join(names, ", ") + ")");
  }
  body.link_index = static_cast<int>(it - spec.links.begin());
  const Entry* pos = m.Find("position");
  body.position =
      pos != nullptr ? ReadExpr(*pos, "body_frame position", false) : DefaultExpr(body.loc);
  Evaluate(body.position, "body_frame: position");
}

void SpecReader::ReadLagrangian(const Entry& entry, ModelSpec& spec) {
  const MapView m = ViewMap(entry.value, entry.value_loc, "'lagrangian'", "lagrangian", {"matrix"});
  BodyLagrangian lag;
  lag.loc = entry.value_loc;
  const Entry& matrix = m.Require("matrix");
  const std::size_t dim = 3 + spec.joints.size();
  const std::string size = std::to_string(dim) + " x " + std::to_string(dim);
  if (!matrix.value.IsSequence()) {
    throw SpecError(matrix.value_loc,
                    "'matrix' must be a list of rows, not " + WithArticle(TypeName(matrix.value)));
  }
  if (matrix.value.size() != dim) {
    throw SpecError(matrix.value_loc, "the lagrangian matrix must be " + size + " (3 + " +
                                          std::to_string(spec.joints.size()) +
                                          " shape variables), but it has " +
                                          std::to_string(matrix.value.size()) + " rows");
  }
  std::size_t i = 0;
  for (const YAML::Node& row : matrix.value) {
    ++i;
    const SourceLoc row_loc = Loc(row, matrix.value_loc);
    if (!row.IsSequence()) {
      throw SpecError(row_loc, "row " + std::to_string(i) +
                                   " of the lagrangian matrix must be a list, not " +
                                   WithArticle(TypeName(row)));
    }
    if (row.size() != dim) {
      throw SpecError(row_loc, "row " + std::to_string(i) + " of the lagrangian matrix has " +
                                   std::to_string(row.size()) + " entries; the matrix must be " +
                                   size);
    }
    std::vector<SpecExpr> entries;
    std::size_t j = 0;
    for (const YAML::Node& item : row) {
      ++j;
      const std::string what =
          "lagrangian matrix entry (" + std::to_string(i) + "," + std::to_string(j) + ")";
      SpecExpr e = ReadExpr(item, Loc(item, row_loc), what, "", /*allow_shape=*/true);
      if (!DependsOnShape(e.value)) Evaluate(e, what);
      entries.push_back(std::move(e));
    }
    lag.matrix.push_back(std::move(entries));
  }
  for (std::size_t r = 0; r < dim; ++r) {
    for (std::size_t c = 0; c < r; ++c) {
      const SpecExpr& lower = lag.matrix[r][c];
      const SpecExpr& upper = lag.matrix[c][r];
      bool symmetric = false;
      try {
        symmetric = GiNaC::normal(lower.value - upper.value).is_zero();
      } catch (const std::exception& ex) {
        throw SpecError(lower.loc,
                        "cannot compare lagrangian matrix entries (" + FirstLine(ex.what()) + ")");
      }
      if (!symmetric) {
        throw SpecError(lower.loc, "the lagrangian matrix is not symmetric: entry (" +
                                       std::to_string(r + 1) + "," + std::to_string(c + 1) + ") '" +
                                       Excerpt(lower.text) + "' differs from entry (" +
                                       std::to_string(c + 1) + "," + std::to_string(r + 1) + ") '" +
                                       Excerpt(upper.text) + "'");
      }
    }
  }
  CheckSemidefinite(lag, matrix.value_loc);
  spec.lagrangian = std::move(lag);
}

// A kinetic energy is never negative: M must be positive semidefinite. Checked at the default
// parameters on a few shapes (shapes where an entry is undefined are skipped).
void SpecReader::CheckSemidefinite(const BodyLagrangian& lag, const SourceLoc& loc) const {
  const std::size_t n = lag.matrix.size();
  const std::size_t s = shape_symbols_.size();
  for (int sample = 0; sample < 3; ++sample) {
    GiNaC::exmap at = defaults_;
    std::string where;
    for (std::size_t j = 0; j < s; ++j) {
      const long jj = static_cast<long>(j);
      // r = 0, 0.7 - 0.45 j, -1.3 + 0.8 j (exact: CLN's double floats throw on underflow)
      const GiNaC::numeric r = sample == 0 ? GiNaC::numeric(0)
                               : sample == 1 ? GiNaC::numeric(70 - 45 * jj, 100)
                                             : GiNaC::numeric(-130 + 80 * jj, 100);
      at[shape_symbols_[j]] = r;
      where += (j ? ", " : "") + shape_names_[j] + " = " + FormatNumber(r.to_double());
    }
    std::vector<double> values(n * n);
    bool defined = true;
    double scale = 0;
    for (std::size_t i = 0; i < n && defined; ++i) {
      for (std::size_t j = 0; j < n && defined; ++j) {
        try {
          const GiNaC::numeric v = NumericValue(lag.matrix[i][j].value, at);
          defined = v.is_real();
          if (defined) values[i * n + j] = v.to_double();
          defined = defined && std::isfinite(values[i * n + j]);
        } catch (const std::exception&) {
          defined = false;
        }
        if (defined) scale = std::max(scale, std::abs(values[i * n + j]));
      }
    }
    if (!defined) continue;
    const std::vector<double> eig = SymmetricEigenvalues(values, n);
    const double lowest = *std::min_element(eig.begin(), eig.end());
    if (lowest < -1e-9 * scale) {
      throw SpecError(loc, "the lagrangian matrix is not positive semidefinite at " + where +
                               " (default parameters): it has the eigenvalue " +
                               FormatNumber(lowest) +
                               ", so the kinetic energy 1/2 v^T M v could be negative");
    }
  }
}

/// Records where each document of a YAML stream starts, and the first quoted scalar without a
/// closing quote (yaml-cpp 0.7 silently ends such a scalar at the end of the stream).
class DocumentCounter : public YAML::EventHandler {
 public:
  explicit DocumentCounter(std::string_view text) : text_(text) {}

  std::vector<YAML::Mark> starts;
  std::optional<YAML::Mark> unterminated;

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    if (unterminated || mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text_.size()) return;
    const auto start = static_cast<std::size_t>(mark.pos);
    const char quote = text_[start];
    if (quote != '"' && quote != '\'') return;
    for (std::size_t i = start + 1; i < text_.size(); ++i) {
      if (quote == '"' && text_[i] == '\\') {
        ++i;
      } else if (text_[i] == quote) {
        if (quote == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
          ++i;  // '' is an escaped quote
        } else {
          return;
        }
      }
    }
    unterminated = mark;
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  std::string_view text_;
};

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

// ---- public API -------------------------------------------------------------------------------

GiNaC::ex ParseExpression(const std::string& text, const std::map<std::string, GiNaC::ex>& symbols,
                          const SourceLoc& loc) {
  try {
    return ParseExpressionImpl(text, symbols, {}, loc);
  } catch (const SpecError&) {
    throw;
  } catch (const std::exception& e) {
    throw SpecError(loc, "invalid expression '" + Excerpt(text) + "': " + FirstLine(e.what()));
  } catch (...) {
    throw SpecError(loc, "invalid expression '" + Excerpt(text) + "'");
  }
}

std::string DefaultLatexName(const std::string& name) {
  std::string base = name;
  std::string sub;
  const std::size_t underscore = name.find('_');
  if (underscore != std::string::npos) {
    base = name.substr(0, underscore);
    sub = name.substr(underscore + 1);
  } else {
    std::size_t k = name.size();
    while (k > 0 && IsDigit(name[k - 1])) --k;
    if (k > 0 && k < name.size()) {
      base = name.substr(0, k);
      sub = name.substr(k);
    }
  }
  if (base.empty()) return LatexAtom(name);
  std::string out = LatexAtom(base);
  if (!sub.empty()) out += "_{" + LatexAtom(sub) + "}";
  return out;
}

bool IsValidIdentifier(const std::string& name) {
  return HasIdentifierSyntax(name) && !IsCppKeyword(name);
}

/// yaml-cpp's message for an error, with a hint when a tab indents the offending line.
std::string YamlErrorMessage(const YAML::Exception& e, std::string_view text) {
  std::string msg = "invalid YAML: " + e.msg;
  if (dynamic_cast<const YAML::DeepRecursion*>(&e) != nullptr) {
    return "invalid YAML: the document is nested too deeply";
  }
  if (e.mark.pos >= 0 && static_cast<std::size_t>(e.mark.pos) <= text.size()) {
    std::size_t begin = text.rfind('\n', static_cast<std::size_t>(e.mark.pos) == 0
                                              ? std::string_view::npos
                                              : static_cast<std::size_t>(e.mark.pos) - 1);
    begin = begin == std::string_view::npos ? 0 : begin + 1;
    const std::size_t first = text.find_first_not_of(" \t", begin);
    if (text.substr(begin, first == std::string_view::npos ? text.size() - begin : first - begin)
            .find('\t') != std::string_view::npos) {
      msg += " (a tab indents this line; YAML indentation must use spaces)";
    }
  }
  return msg;
}

SourceLoc MarkLoc(const YAML::Mark& mark, const std::string& path) {
  if (mark.line < 0) return SourceLoc{path, 1, 1};
  return SourceLoc{path, mark.line + 1, mark.column + 1};
}

YamlSource LoadYamlSource(const std::string& text_in, const std::string& display_path,
                          const std::string& kind, const std::string& expected) {
  CheckSourceText(text_in, display_path, kind);
  YamlSource source;
  // A byte order mark is allowed at the start; yaml-cpp's positions then count from after it.
  source.text = text_in.rfind("\xef\xbb\xbf", 0) == 0 ? text_in.substr(3) : text_in;
  const std::string& text = source.text;
  try {
    // Count the documents first (at most two). YAML::LoadAll is not used: yaml-cpp 0.7 loops
    // forever, allocating, on streams such as a stray top-level ',' (jbeder/yaml-cpp#1040), where
    // the parser reports empty documents without consuming anything.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter(text);
    while (counter.starts.size() < 2 && parser.HandleNextDocument(counter)) {
    }
    if (counter.unterminated) {
      throw SpecError(MarkLoc(*counter.unterminated, display_path),
                      "invalid YAML: quoted string without a closing quote");
    }
    if (counter.starts.empty()) {
      throw SpecError(SourceLoc{display_path, 1, 1}, "the " + kind + " is empty; expected " + expected);
    }
    if (counter.starts.size() > 1) {
      const YAML::Mark& first = counter.starts[0];
      const YAML::Mark& second = counter.starts[1];
      if (second.pos == first.pos && second.pos >= 0 &&
          static_cast<std::size_t>(second.pos) < text.size()) {
        throw SpecError(
            MarkLoc(second, display_path),
            "invalid YAML: unexpected " + DescribeChar(text[static_cast<std::size_t>(second.pos)]));
      }
      throw SpecError(MarkLoc(second, display_path), "the " + kind + " must be a single YAML document");
    }
    source.root = YAML::Load(text);
  } catch (const SpecError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw SpecError(MarkLoc(e.mark, display_path), YamlErrorMessage(e, text));
  } catch (const std::exception& e) {
    throw SpecError(SourceLoc{display_path, 1, 1}, std::string("invalid YAML: ") + e.what());
  }
  return source;
}

std::string ReadSourceFile(const std::string& path, const std::string& kind) {
  std::string text;
  bool ok = false;
  try {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      ok = !in.bad();
    }
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw SpecError(SourceLoc{path, 0, 0}, "cannot read " + kind);
  return text;
}

ModelSpec ParseSpecText(const std::string& text, const std::string& display_path) {
  ModelSpec spec;
  spec.path = display_path;
  spec.source_text = text;
  const YamlSource source =
      LoadYamlSource(text, display_path, "spec", "a map with keys model, links, joints and body_frame");
  ReadYamlRoot(source, display_path, "spec", [&] { SpecReader(display_path).Read(source.root, spec); });
  return spec;
}

ModelSpec ParseSpecFile(const std::string& path) { return ParseSpecText(ReadSourceFile(path, "spec file"), path); }

}  // namespace locogen::gen
