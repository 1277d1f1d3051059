// The expression language of expression.h, its parser: a recursive-descent parser with a depth
// limit builds an arena of nodes (children before parents), which is compiled into a postfix stack
// program with the operands of every binary node ordered by Sethi-Ullman numbers. The program runs
// in expression_eval.cpp.
#include "locogen/runtime/expression.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <system_error>
#include <utility>

#include "expression_ops.h"
#include "locogen/runtime/text.h"

namespace locogen::runtime {

namespace {

using namespace expression_ops;  // the stack machine's operations

struct Function {
  std::string_view name;
  Op op;
};

constexpr Function kFunctions[] = {{"sin", kSin}, {"cos", kCos},   {"tan", kTan},
                                   {"exp", kExp}, {"sqrt", kSqrt}, {"abs", kAbs}};

constexpr std::string_view kFunctionList = "sin, cos, tan, exp, sqrt, abs";

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool IsIdentStart(char c) { return IsLetter(c) || c == '_'; }
bool IsIdentChar(char c) { return IsIdentStart(c) || IsDigit(c); }
bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool IsIdentifier(std::string_view s) {
  if (s.empty() || !IsIdentStart(s.front())) return false;
  return std::all_of(s.begin(), s.end(), IsIdentChar);
}

const Function* FindFunction(std::string_view name) {
  for (const Function& f : kFunctions) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

/// True for characters that can appear in an expression at all.
bool IsLanguageChar(char c) {
  return IsIdentChar(c) || IsSpace(c) || c == '.' || c == '+' || c == '-' || c == '*' || c == '/' || c == '^' ||
         c == '(' || c == ')';
}

/// At most `max` characters of s for messages; control characters become spaces.
std::string Excerpt(std::string_view s, std::size_t max = 40) {
  std::string out;
  for (char c : s.substr(0, std::min(s.size(), max))) {
    const auto byte = static_cast<unsigned char>(c);
    out += (byte < 0x20 || byte == 0x7f) ? ' ' : c;
  }
  if (s.size() > max) out += "...";
  return out;
}

void CheckVariables(const std::vector<std::string>& variables) {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const std::string& v = variables[i];
    if (!IsIdentifier(v)) {
      throw std::invalid_argument("expression variable '" + v + "' is not an identifier");
    }
    if (v == "pi" || FindFunction(v) != nullptr) {
      throw std::invalid_argument("expression variable '" + v + "' clashes with a constant or function name");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (variables[j] == v) {
        throw std::invalid_argument("duplicate expression variable '" + v + "'");
      }
    }
  }
}

/// "t" / "t, u" / "none" for messages.
std::string VariableList(const std::vector<std::string>& variables) {
  if (variables.empty()) return "none";
  std::string out;
  for (const std::string& v : variables) {
    if (!out.empty()) out += ", ";
    out += v;
  }
  return out;
}

}  // namespace

// ---- parsing ------------------------------------------------------------------------------------

ExpressionError::ExpressionError(std::size_t offset, const std::string& msg)
    : std::runtime_error(msg), offset_(offset) {}

/// Parses s[begin, end) of a larger text; offsets in errors are into the whole text.
class ExpressionParser {
 public:
  ExpressionParser(std::string_view s, std::size_t begin, std::size_t end, const std::vector<std::string>& variables)
      : s_(s), pos_(begin), begin_(begin), end_(end), variables_(variables) {}

  Expression Parse() {
    if (end_ - begin_ > Expression::kMaxLength) {
      throw ExpressionError(begin_ + Expression::kMaxLength,
                            "expression is too long (" + std::to_string(end_ - begin_) + " characters; at most " +
                                std::to_string(Expression::kMaxLength) + ")");
    }
    SkipSpace();
    if (AtEnd()) throw ExpressionError(pos_, "empty expression");
    const int root = ParseSum();
    SkipSpace();
    if (!AtEnd()) {
      const char c = Peek();
      if (c == ')') throw ExpressionError(pos_, "unbalanced ')': no matching '('");
      throw UnexpectedAfterOperand("expected an operator or the end of the expression");
    }
    return Compile(root);
  }

 private:
  struct Node {
    Op op;
    int a = -1, b = -1;  // children (arena indices)
    std::int32_t index = 0;
    double value = 0;
    int need = 1;  // Sethi-Ullman number: stack slots to evaluate the subtree
  };

  bool AtEnd() const { return pos_ >= end_; }
  char Peek() const { return s_[pos_]; }
  void SkipSpace() {
    while (!AtEnd() && IsSpace(Peek())) ++pos_;
  }

  void Enter(std::size_t offset) {
    if (++depth_ > Expression::kMaxDepth) {
      throw ExpressionError(
          offset, "expression is nested too deeply (more than " + std::to_string(Expression::kMaxDepth) + " levels)");
    }
  }
  void Leave() { --depth_; }

  int Leaf(Op op, std::int32_t index, double value) {
    Node n{op};
    n.index = index;
    n.value = value;
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }
  int Unary(Op op, int a) {
    Node n{op};
    n.a = a;
    n.need = nodes_[static_cast<std::size_t>(a)].need;
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }
  int Binary(Op op, int a, int b) {
    Node n{op};
    n.a = a;
    n.b = b;
    const int na = nodes_[static_cast<std::size_t>(a)].need;
    const int nb = nodes_[static_cast<std::size_t>(b)].need;
    n.need = na == nb ? na + 1 : std::max(na, nb);
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }

  /// The error for a character found where an operator (or the end) was expected.
  ExpressionError UnexpectedAfterOperand(const std::string& expected) const {
    const char c = Peek();
    if (!IsLanguageChar(c)) return InvalidChar();
    std::string msg = expected + ", found " + DescribeChar(c);
    if (IsIdentChar(c) || c == '(' || c == '.') {
      msg += " (there is no implicit multiplication; write '*')";
    }
    return ExpressionError(pos_, msg);
  }

  ExpressionError InvalidChar() const {
    const char c = Peek();
    std::string msg = "unexpected character " + DescribeChar(c);
    if (c == ',') msg += " (separate assignments with ';'; functions take one argument)";
    if (c == ';') msg += " (';' separates assignments, not expressions)";
    return ExpressionError(pos_, msg);
  }

  // sum := product (('+' | '-') product)*
  int ParseSum() { return ParseLeftAssociative('+', kAdd, '-', kSub, &ExpressionParser::ParseProduct); }

  // product := unary (('*' | '/') unary)*
  int ParseProduct() { return ParseLeftAssociative('*', kMul, '/', kDiv, &ExpressionParser::ParseUnary); }

  // operand ((first | second) operand)*, the operators left-associative.
  int ParseLeftAssociative(char first, Op first_op, char second, Op second_op, int (ExpressionParser::*operand)()) {
    int lhs = (this->*operand)();
    for (;;) {
      SkipSpace();
      if (AtEnd() || (Peek() != first && Peek() != second)) return lhs;
      const Op op = Peek() == first ? first_op : second_op;
      last_op_ = Peek();
      ++pos_;
      lhs = Binary(op, lhs, (this->*operand)());
    }
  }

  // unary := ('-' | '+') unary | power
  int ParseUnary() {
    SkipSpace();
    if (!AtEnd() && (Peek() == '-' || Peek() == '+')) {
      const bool negate = Peek() == '-';
      Enter(pos_);
      last_op_ = Peek();
      ++pos_;
      const int operand = ParseUnary();
      Leave();
      return negate ? Unary(kNeg, operand) : operand;
    }
    return ParsePower();
  }

  // power := primary ('^' unary)?
  int ParsePower() {
    const int base = ParsePrimary();
    SkipSpace();
    if (AtEnd() || Peek() != '^') return base;
    Enter(pos_);
    last_op_ = '^';
    ++pos_;
    const int exponent = ParseUnary();
    Leave();
    return Binary(kPow, base, exponent);
  }

  // '(' sum ')', at the '('.
  int ParseParenthesized() {
    const std::size_t open = pos_;
    Enter(open);
    ++pos_;
    last_op_ = '(';
    const int inner = ParseSum();
    ExpectClose(open);
    Leave();
    return inner;
  }

  // primary := NUMBER | 'pi' | VARIABLE | FUNCTION '(' sum ')' | '(' sum ')'
  int ParsePrimary() {
    SkipSpace();
    if (AtEnd()) {
      throw ExpressionError(pos_, std::string("expected an operand after '") + last_op_ + "'");
    }
    const char c = Peek();
    if (IsDigit(c) || (c == '.' && pos_ + 1 < end_ && IsDigit(s_[pos_ + 1]))) {
      return ParseNumber();
    }
    if (IsIdentStart(c)) return ParseName();
    if (c == '(') return ParseParenthesized();
    if (!IsLanguageChar(c)) throw InvalidChar();
    std::string msg = "expected an operand (a number, name or '('), found " + DescribeChar(c);
    if (c == '*' && pos_ > begin_ && s_[pos_ - 1] == '*') {
      msg += " ('**' is not an operator; write '^' for powers)";
    }
    throw ExpressionError(pos_, msg);
  }

  void ExpectClose(std::size_t open) {
    SkipSpace();
    if (!AtEnd() && Peek() == ')') {
      ++pos_;
      return;
    }
    const std::string what = "the '(' at offset " + std::to_string(open);
    if (AtEnd()) throw ExpressionError(pos_, "missing ')' to close " + what);
    throw UnexpectedAfterOperand("expected an operator or ')' to close " + what);
  }

  int ParseNumber() {
    const std::size_t start = pos_;
    std::size_t j = pos_;
    while (j < end_ && IsDigit(s_[j])) ++j;
    if (j < end_ && s_[j] == '.') {
      ++j;
      while (j < end_ && IsDigit(s_[j])) ++j;
    }
    const std::size_t mantissa_end = j;
    if (j < end_ && (s_[j] == 'e' || s_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < end_ && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k >= end_ || !IsDigit(s_[k])) {
        throw ExpressionError(
            start, "malformed number '" + Excerpt(s_.substr(start, k - start)) + "': the exponent has no digits");
      }
      while (k < end_ && IsDigit(s_[k])) ++k;
      j = k;
    }
    if (j < end_ && (s_[j] == '.' || IsDigit(s_[j]))) {
      std::size_t k = j;
      while (k < end_ && (IsDigit(s_[k]) || s_[k] == '.')) ++k;
      throw ExpressionError(start, "malformed number '" + Excerpt(s_.substr(start, k - start)) + "'");
    }
    const std::string_view token = s_.substr(start, j - start);
    double value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc::result_out_of_range) {
      if (Overflows(token, mantissa_end - start)) {
        throw ExpressionError(start, "number '" + Excerpt(token) + "' is too large for a double");
      }
      value = 0;  // underflow: the nearest double is 0
    } else if (ec != std::errc() || ptr != token.data() + token.size()) {
      throw ExpressionError(start, "malformed number '" + Excerpt(token) + "'");
    }
    if (!std::isfinite(value)) {
      throw ExpressionError(start, "number '" + Excerpt(token) + "' is too large for a double");
    }
    pos_ = j;
    return Leaf(kConst, 0, value);
  }

  /// For a literal out of the double range: true if it is too large (not too small). The decimal
  /// exponent of the leading significant digit decides; it is far from 0 either way.
  static bool Overflows(std::string_view token, std::size_t mantissa_len) {
    const std::string_view mantissa = token.substr(0, mantissa_len);
    long lead = 0;  // decimal exponent of the first nonzero digit, before the e-part
    const std::size_t dot = mantissa.find('.');
    const std::size_t int_len = dot == std::string_view::npos ? mantissa.size() : dot;
    const std::size_t first = mantissa.find_first_of("123456789");
    if (first == std::string_view::npos) return false;  // zero never overflows
    lead = first < int_len ? static_cast<long>(int_len - first) - 1 : -static_cast<long>(first - int_len);
    long exp = 0;
    if (mantissa_len < token.size()) {
      std::string_view e = token.substr(mantissa_len + 1);
      bool negative = false;
      if (!e.empty() && (e.front() == '+' || e.front() == '-')) {
        negative = e.front() == '-';
        e.remove_prefix(1);
      }
      for (char c : e) {
        exp = std::min(exp * 10 + (c - '0'), 1000000L);  // saturate; only the sign matters
      }
      if (negative) exp = -exp;
    }
    return lead + exp > 0;
  }

  int ParseName() {
    const std::size_t start = pos_;
    std::size_t j = pos_;
    while (j < end_ && IsIdentChar(s_[j])) ++j;
    const std::string_view name = s_.substr(start, j - start);
    pos_ = j;
    SkipSpace();
    const bool call = !AtEnd() && Peek() == '(';
    if (const Function* f = FindFunction(name)) {
      if (!call) {
        std::string msg = "expected '(' after the function name '" + std::string(name) + "'";
        if (!AtEnd()) msg += ", found " + DescribeChar(Peek());
        throw ExpressionError(pos_, msg);
      }
      return Unary(f->op, ParseParenthesized());
    }
    int leaf = -1;
    if (name == "pi") {
      leaf = Leaf(kConst, 0, std::numbers::pi);
    } else {
      for (std::size_t i = 0; i < variables_.size(); ++i) {
        if (variables_[i] == name) leaf = Leaf(kVar, static_cast<std::int32_t>(i), 0);
      }
    }
    if (leaf < 0) {
      const std::string shown = "'" + Excerpt(name) + "'";
      if (call) {
        throw ExpressionError(start, "unknown name " + shown + " (functions: " + std::string(kFunctionList) + ")");
      }
      throw ExpressionError(start,
                            "unknown name " + shown + " (variables: " + VariableList(variables_) + "; constant: pi)");
    }
    if (call) throw ExpressionError(start, "'" + std::string(name) + "' is not a function");
    return leaf;
  }

  /// Emits the postfix program. Iterative (the tree of a long sum is as deep as it is long).
  Expression Compile(int root) {
    Expression e;
    e.text_ = std::string(s_.substr(begin_, end_ - begin_));
    e.num_variables_ = static_cast<int>(variables_.size());
    e.code_.reserve(nodes_.size());
    struct Frame {
      int node;
      int state;  // 0: children not emitted yet; 1: emitted, emit the node itself
    };
    std::vector<Frame> stack;
    stack.push_back({root, 0});
    int depth = 0, max_depth = 0;  // simulated evaluation stack
    while (!stack.empty()) {
      const Frame f = stack.back();
      stack.pop_back();
      const Node& n = nodes_[static_cast<std::size_t>(f.node)];
      if (n.a < 0) {  // leaf
        e.code_.push_back({static_cast<std::uint8_t>(n.op), n.index, n.value});
        if (n.op == kVar) e.constant_ = false;
        max_depth = std::max(max_depth, ++depth);
        continue;
      }
      const bool binary = n.b >= 0;
      const bool swap =
          binary && nodes_[static_cast<std::size_t>(n.b)].need > nodes_[static_cast<std::size_t>(n.a)].need;
      if (f.state == 0) {
        stack.push_back({f.node, 1});
        if (binary) {  // pushed in reverse: the first-evaluated child is on top
          stack.push_back({swap ? n.a : n.b, 0});
          stack.push_back({swap ? n.b : n.a, 0});
        } else {
          stack.push_back({n.a, 0});
        }
        continue;
      }
      Op op = n.op;
      if (swap) {
        if (op == kSub) op = kRSub;
        if (op == kDiv) op = kRDiv;
        if (op == kPow) op = kRPow;
      }
      if (binary) --depth;
      e.code_.push_back({static_cast<std::uint8_t>(op), 0, 0});
    }
    e.stack_size_ = max_depth;
    if (max_depth > Expression::kMaxStack) {  // cannot happen within kMaxLength
      throw ExpressionError(begin_, "expression is too complex");
    }
    return e;
  }

  std::string_view s_;
  std::size_t pos_, begin_, end_;
  const std::vector<std::string>& variables_;
  std::vector<Node> nodes_;
  int depth_ = 0;
  char last_op_ = ' ';
};

Expression Expression::Parse(std::string_view text, const std::vector<std::string>& variables) {
  CheckVariables(variables);
  return ExpressionParser(text, 0, text.size(), variables).Parse();
}

// ---- assignments --------------------------------------------------------------------------------

std::vector<Expression> ParseAssignments(std::string_view text, const std::vector<std::string>& names,
                                         const std::vector<std::string>& variables) {
  CheckVariables(variables);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!IsIdentifier(names[i])) {
      throw std::invalid_argument("assignment name '" + names[i] + "' is not an identifier");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (names[j] == names[i]) {
        throw std::invalid_argument("duplicate assignment name '" + names[i] + "'");
      }
    }
  }
  auto name_list = [&names] {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? std::string("none") : out;
  };
  if (text.size() > kMaxAssignmentsLength) {
    throw ExpressionError(kMaxAssignmentsLength, "text is too long (" + std::to_string(text.size()) +
                                                     " characters; at most " + std::to_string(kMaxAssignmentsLength) +
                                                     ")");
  }
  const std::size_t n = text.size();
  auto skip_space = [&](std::size_t i) {
    while (i < n && IsSpace(text[i])) ++i;
    return i;
  };
  std::vector<std::size_t> assigned_at(names.size(), std::string_view::npos);
  std::vector<Expression> slots(names.size(), Expression::Parse("0", {}));
  std::size_t pos = skip_space(0);
  if (pos == n) {
    throw ExpressionError(pos, "empty text; expected assignments 'NAME = EXPR; ...' for " + name_list());
  }
  while (pos < n) {
    // NAME
    const std::size_t name_start = pos;
    std::size_t j = pos;
    while (j < n && IsIdentChar(text[j])) ++j;
    if (j == pos || !IsIdentStart(text[pos])) {
      throw ExpressionError(pos, "expected a name (one of: " + name_list() + ") at the start of an assignment, found " +
                                     DescribeChar(text[pos]));
    }
    const std::string name(text.substr(name_start, j - name_start));
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      throw ExpressionError(name_start,
                            "unknown name '" + Excerpt(name) + "' on the left of '='; expected one of: " + name_list());
    }
    const auto slot = static_cast<std::size_t>(it - names.begin());
    if (assigned_at[slot] != std::string_view::npos) {
      throw ExpressionError(name_start, "duplicate assignment to '" + name + "' (first assigned at offset " +
                                            std::to_string(assigned_at[slot]) + ")");
    }
    assigned_at[slot] = name_start;
    // '='
    pos = skip_space(j);
    if (pos >= n || text[pos] != '=') {
      throw ExpressionError(
          pos, "expected '=' after '" + name + "'" +
                   (pos >= n ? std::string(", found the end of the text") : ", found " + DescribeChar(text[pos])));
    }
    // EXPR up to the next ';'
    const std::size_t expr_begin = skip_space(pos + 1);
    std::size_t expr_end = text.find(';', expr_begin);
    if (expr_end == std::string_view::npos) expr_end = n;
    std::size_t trimmed_end = expr_end;
    while (trimmed_end > expr_begin && IsSpace(text[trimmed_end - 1])) --trimmed_end;
    if (trimmed_end == expr_begin) {
      throw ExpressionError(expr_begin, "empty expression for '" + name + "'");
    }
    slots[slot] = ExpressionParser(text, expr_begin, trimmed_end, variables).Parse();
    // ';' or the end
    if (expr_end == n) break;
    pos = skip_space(expr_end + 1);
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (assigned_at[i] == std::string_view::npos) missing.push_back("'" + names[i] + "'");
  }
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw ExpressionError(
        n, std::string(missing.size() == 1 ? "missing assignment to " : "missing assignments to ") + list);
  }
  return slots;
}

// ---- error reports ------------------------------------------------------------------------------

std::string FormatExpressionError(std::string_view text, const ExpressionError& error) {
  const std::size_t offset = std::min(error.offset(), text.size());
  std::size_t line_begin = 0;
  if (offset > 0) {
    const std::size_t nl = text.rfind('\n', offset - 1);
    if (nl != std::string_view::npos) line_begin = nl + 1;
  }
  std::size_t line_end = text.find('\n', offset);
  if (line_end == std::string_view::npos) line_end = text.size();
  constexpr std::size_t kContext = 60;
  std::size_t from = line_begin, to = line_end;
  std::string prefix, suffix;
  if (offset - from > kContext) {
    from = offset - kContext;
    prefix = "...";
  }
  if (to - offset > kContext) {
    to = offset + kContext;
    suffix = "...";
  }
  std::string line = prefix;
  for (char c : text.substr(from, to - from)) {
    const auto byte = static_cast<unsigned char>(c);
    line += (byte < 0x20 || byte == 0x7f) ? ' ' : c;
  }
  line += suffix;
  const std::size_t caret = prefix.size() + (offset - from);
  return std::string(error.what()) + "\n  " + line + "\n  " + std::string(caret, ' ') + "^";
}

}  // namespace locogen::runtime
