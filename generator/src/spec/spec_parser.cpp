// Spec parsing: YAML text -> validated ModelSpec. The contract is docs/spec-format.md; every
// problem is reported as a SpecError at the offending YAML node (1-based line and column).
//
// Expressions are scanned before GiNaC sees them: the scan reads numeric literals as exact
// rationals (0.16 -> 4/25), checks every name (declared parameter, allowed shape variable, allowed
// function) so that errors name the culprit, and bounds the nesting depth so GiNaC's
// recursive-descent parser cannot exhaust the stack. GiNaC then parses the text with placeholders
// for the literals, and the exact values go in once the tree has been checked.
#include "locogen/spec/spec_parser.h"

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
constexpr int kMaxParenDepth = 128;         // GiNaC's parser recurses once per level
constexpr int kMaxUnaryOperators = 256;     // ... and once per unary sign
constexpr long kMaxLiteralExponent = 1000;  // |decimal exponent| of an exact literal
constexpr std::size_t kMaxExponentDigits = 6;
constexpr std::size_t kMaxLiteralDigits = 1000;
constexpr int kMaxExponent = 1000;        // |constant exponent| in an expression
constexpr double kMaxExactBits = 100000;  // size of an exactly computed power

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
  for (char c : text) out += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  constexpr std::size_t kMax = 60;
  if (out.size() > kMax) out = out.substr(0, kMax - 3) + "...";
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

std::string FirstLine(const std::string& what) {
  const std::size_t nl = what.find('\n');
  return nl == std::string::npos ? what : what.substr(0, nl);
}

std::string DescribeChar(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte < 0x20 || byte >= 0x7f) {
    static constexpr char kHex[] = "0123456789abcdef";
    return std::string("byte 0x") + kHex[byte >> 4] + kHex[byte & 0xf];
  }
  return std::string("'") + c + "'";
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
  std::string text;                      ///< for GiNaC: literals replaced by placeholder names
  std::vector<GiNaC::numeric> literals;  ///< exact value of placeholder k
  std::string placeholder_prefix;        ///< placeholder k is prefix + k
};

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
  const GiNaC::numeric value(mantissa.c_str());
  const GiNaC::numeric ten_power = GiNaC::numeric(10).power(static_cast<int>(scale));
  return value * ten_power;
}

/// A prefix that neither a known name nor an identifier in `text` starts with.
std::string ChoosePlaceholderPrefix(const std::string& text,
                                    const std::map<std::string, GiNaC::ex>& symbols) {
  std::string prefix = "lit";
  auto clashes = [&](const std::string& p) {
    for (const auto& [name, sym] : symbols) {
      if (name.rfind(p, 0) == 0) return true;
    }
    for (std::size_t i = 0; i < text.size(); ++i) {
      const bool starts = IsAsciiLetter(text[i]) && (i == 0 || !IsIdentChar(text[i - 1]));
      if (starts && text.compare(i, p.size(), p) == 0) return true;
    }
    return false;
  };
  while (clashes(prefix)) prefix = "z" + prefix;
  return prefix;
}

/// Scans `text`: checks characters, names and nesting, and replaces the literals by placeholders.
PreparedExpression PrepareExpression(const std::string& text,
                                     const std::map<std::string, GiNaC::ex>& symbols,
                                     const ForbiddenNames& forbidden, const SourceLoc& loc) {
  const std::size_t n = text.size();
  if (std::all_of(text.begin(), text.end(), IsSpace)) throw SpecError(loc, "empty expression");
  PreparedExpression out;
  out.placeholder_prefix = ChoosePlaceholderPrefix(text, symbols);
  out.text.reserve(n + 16);
  int depth = 0;
  int unary = 0;
  bool expect_operand = true;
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
        throw SpecError(loc, "undefined name '" + name + "'");
      }
      out.text += name;
      i = j;
      expect_operand = false;
    } else if (IsDigit(c) || (c == '.' && i + 1 < n && IsDigit(text[i + 1]))) {
      out.text += " " + out.placeholder_prefix + std::to_string(out.literals.size()) + " ";
      out.literals.push_back(ReadNumber(text, i, loc));
      expect_operand = false;
    } else if (c == '(') {
      if (++depth > kMaxParenDepth) throw SpecError(loc, "expression is nested too deeply");
      out.text += c;
      ++i;
      expect_operand = true;
    } else if (c == ')') {
      --depth;
      out.text += c;
      ++i;
      expect_operand = false;
    } else if (c == '+' || c == '-' || c == '*' || c == '/' || c == '^') {
      if (expect_operand && (c == '+' || c == '-') && ++unary > kMaxUnaryOperators) {
        throw SpecError(loc, "expression has too many unary signs");
      }
      out.text += c;
      ++i;
      expect_operand = true;
    } else {
      throw SpecError(loc, "unexpected character " + DescribeChar(c) + " in expression '" +
                               Excerpt(text) + "'");
    }
  }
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

/// Substitutes the exact literal values into a placeholder tree, bottom-up, and refuses every
/// power that would be too expensive to compute exactly before GiNaC computes it.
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
    return e.map(*this);
  }

 private:
  static double Bits(const GiNaC::numeric& n) {
    if (!n.is_rational()) return 64;
    return static_cast<double>(n.numer().int_length() + n.denom().int_length()) + 2;
  }

  void CheckPower(const GiNaC::ex& base, const GiNaC::ex& exponent) const {
    if (!GiNaC::is_a<GiNaC::numeric>(exponent)) return;  // symbolic: never expanded
    const auto& p = GiNaC::ex_to<GiNaC::numeric>(exponent);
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

GiNaC::ex ParseExpressionImpl(const std::string& text,
                              const std::map<std::string, GiNaC::ex>& symbols,
                              const ForbiddenNames& forbidden, const SourceLoc& loc) {
  const PreparedExpression prepared = PrepareExpression(text, symbols, forbidden, loc);
  GiNaC::symtab table(symbols.begin(), symbols.end());
  table.emplace("pi", GiNaC::Pi);
  GiNaC::exmap literals;
  for (std::size_t k = 0; k < prepared.literals.size(); ++k) {
    const std::string name = prepared.placeholder_prefix + std::to_string(k);
    const GiNaC::symbol placeholder(name);
    table.emplace(name, placeholder);
    literals.emplace(placeholder, prepared.literals[k]);
  }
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
    throw SpecError(
        loc, "syntax error in expression '" + Excerpt(text) + "': " + CleanGinacMessage(e.what()));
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

  /// An identifier; `symbol` names (parameters, shape variables) must also not be reserved.
  std::string ReadName(const Entry& entry, bool symbol) const {
    const std::string name = ReadString(entry);
    if (!HasIdentifierSyntax(name)) {
      throw SpecError(entry.value_loc,
                      "invalid name '" + Excerpt(name) +
                          "': a name must start with a letter and contain only letters, digits "
                          "and '_'");
    }
    if (IsCppKeyword(name)) {
      throw SpecError(entry.value_loc, "invalid name '" + name + "': it is a C++ keyword");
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
    GiNaC::ex v;
    try {
      v = e.value.subs(defaults_).evalf();
    } catch (const std::exception& ex) {
      throw SpecError(e.loc, what + " cannot be evaluated at the default parameters (" +
                                 FirstLine(ex.what()) + ")");
    }
    if (!GiNaC::is_a<GiNaC::numeric>(v)) {
      throw SpecError(e.loc, what + " does not evaluate to a number at the default parameters");
    }
    const GiNaC::numeric num = GiNaC::ex_to<GiNaC::numeric>(v);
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
  if (const Entry* e = top.Find("description")) spec.description = ReadString(*e);
  spec.links_loc = links.key_loc;

  if (const Entry* e = top.Find("parameters")) {
    for (const YAML::Node& item : RequireList(*e)) {
      const SourceLoc loc = Loc(item, e->value_loc);
      if (!item.IsMap()) {
        throw SpecError(
            loc, "each entry of 'parameters' must be a map, not " + WithArticle(TypeName(item)));
      }
      ReadParameter(item, loc, spec);
    }
  }

  for (const YAML::Node& item : RequireList(joints)) {
    const SourceLoc loc = Loc(item, joints.value_loc);
    if (!item.IsMap()) {
      throw SpecError(loc,
                      "each entry of 'joints' must be a map, not " + WithArticle(TypeName(item)));
    }
    ReadJoint(item, loc, spec);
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
  if (const Entry* e = m.Find("unit")) p.unit = ReadString(*e);
  if (const Entry* e = m.Find("description")) p.description = ReadString(*e);
  p.latex = DefaultLatexName(p.name);
  if (const Entry* e = m.Find("latex")) p.latex = ReadString(*e);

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
  if (const Entry* e = m.Find("latex")) j.latex = ReadString(*e);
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
  spec.lagrangian = std::move(lag);
}

/// Records where each document of a YAML stream starts.
class DocumentCounter : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

SourceLoc MarkLoc(const YAML::Mark& mark, const std::string& path) {
  if (mark.line < 0) return SourceLoc{path, 1, 1};
  return SourceLoc{path, mark.line + 1, mark.column + 1};
}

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

ModelSpec ParseSpecText(const std::string& text, const std::string& display_path) {
  ModelSpec spec;
  spec.path = display_path;
  spec.source_text = text;
  YAML::Node root;
  try {
    // Count the documents first (at most two). YAML::LoadAll is not used: yaml-cpp 0.7 loops
    // forever, allocating, on streams such as a stray top-level ',' (jbeder/yaml-cpp#1040), where
    // the parser reports empty documents without consuming anything.
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    while (counter.starts.size() < 2 && parser.HandleNextDocument(counter)) {
    }
    if (counter.starts.empty()) {
      throw SpecError(SourceLoc{display_path, 1, 1},
                      "the spec is empty; expected a map with keys model, links, joints and "
                      "body_frame");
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
      throw SpecError(MarkLoc(second, display_path), "the spec must be a single YAML document");
    }
    root = YAML::Load(text);
  } catch (const SpecError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw SpecError(MarkLoc(e.mark, display_path), "invalid YAML: " + e.msg);
  } catch (const std::exception& e) {
    throw SpecError(SourceLoc{display_path, 1, 1}, std::string("invalid YAML: ") + e.what());
  }
  const SourceLoc root_loc = MarkLoc(root.Mark(), display_path);
  try {
    SpecReader(display_path).Read(root, spec);
  } catch (const SpecError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw SpecError(e.mark.line >= 0 ? MarkLoc(e.mark, display_path) : root_loc, e.msg);
  } catch (const std::exception& e) {
    throw SpecError(root_loc, std::string("internal error while reading the spec: ") + e.what());
  } catch (...) {
    throw SpecError(root_loc, "internal error while reading the spec");
  }
  return spec;
}

ModelSpec ParseSpecFile(const std::string& path) {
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
  if (!ok) throw SpecError(SourceLoc{path, 0, 0}, "cannot read spec file");
  return ParseSpecText(text, path);
}

}  // namespace locogen::gen
