// The width estimate of TeX at 10pt and the line breaker of forms (form.h): pieces of a form that
// fit a line, breaking sums before their signs, products between factors, long fractions, roots
// and calls inside big delimiters.
#include <algorithm>
#include <cctype>
#include <deque>
#include <string>
#include <vector>

#include "form.h"

namespace locogen::gen::latex {
namespace {

// ---- width estimate --------------------------------------------------------------------------

// The group {...} starting at s[i] (s[i] == '{'); returns its contents and moves i past it.
std::string Group(const std::string& s, std::size_t& i) {
  if (i >= s.size()) return "";
  if (s[i] != '{') {  // a single token
    if (s[i] == '\\') {
      std::size_t j = i + 1;
      while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
      if (j == i + 1) ++j;
      std::string t = s.substr(i, j - i);
      i = j;
      return t;
    }
    return std::string(1, s[i++]);
  }
  int depth = 0;
  const std::size_t start = i + 1;
  for (; i < s.size(); ++i) {
    if (s[i] == '{') ++depth;
    if (s[i] == '}' && --depth == 0) break;
  }
  const std::string g = s.substr(start, i - start);
  ++i;
  return g;
}

double WidthOf(const std::string& s);

double Command(const std::string& name, const std::string& s, std::size_t& i) {
  static const char* const kGreek[] = {"alpha",    "beta",    "gamma",    "delta", "epsilon", "varepsilon", "zeta",
                                       "eta",      "theta",   "vartheta", "iota",  "kappa",   "lambda",     "mu",
                                       "nu",       "xi",      "pi",       "varpi", "rho",     "varrho",     "sigma",
                                       "varsigma", "tau",     "upsilon",  "phi",   "varphi",  "chi",        "psi",
                                       "omega",    "partial", "ell",      "nabla"};
  for (const char* g : kGreek) {
    if (name == g) return 6.2;
  }
  if (name == "frac" || name == "tfrac" || name == "dfrac") {
    const double a = WidthOf(Group(s, i));
    const double b = WidthOf(Group(s, i));
    return std::max(a, b) * (name == "tfrac" ? 0.72 : 1.0) + 2.4;
  }
  if (name == "sqrt") return WidthOf(Group(s, i)) + 10;
  if (name == "sin" || name == "cos" || name == "tan" || name == "log" || name == "exp" || name == "det" ||
      name == "sgn") {
    return 15.5;  // the name and the thin spaces around an operator
  }
  if (name == "operatorname" || name == "mathrm" || name == "text" || name == "texttt" || name == "textrm") {
    return 5.6 * static_cast<double>(Group(s, i).size());
  }
  if (name == "mathbb" || name == "mathcal" || name == "mathfrak" || name == "mathbf") {
    return 8.0 * static_cast<double>(Group(s, i).size());
  }
  if (name == "dot" || name == "ddot" || name == "tilde" || name == "hat" || name == "bar" || name == "vec") {
    return WidthOf(Group(s, i)) + 0.5;
  }
  if (name == "left" || name == "right" || name == "bigl" || name == "bigr" || name == "Bigl" || name == "Bigr" ||
      name == "biggl" || name == "biggr") {
    if (i < s.size() && s[i] == '\\') {
      Group(s, i);
    } else if (i < s.size()) {
      ++i;
    }
    return 5.0;
  }
  if (name == "cdot") return 7.8;
  if (name == "quad") return 10;
  if (name == "qquad") return 20;
  if (name == "langle" || name == "rangle") return 3.9;
  if (name == "equiv" || name == "leq" || name == "geq" || name == "neq") return 13.5;
  if (name == "pmod") return 36 + WidthOf(Group(s, i));
  if (name == "textstyle" || name == "displaystyle" || name == "limits" || name == "nolimits") return 0;
  if (name == "sum" || name == "prod") return 14;
  if (name == "times") return 12.5;
  if (name == "Gamma" || name == "Delta" || name == "Theta" || name == "Lambda" || name == "Xi" || name == "Pi" ||
      name == "Sigma" || name == "Upsilon" || name == "Phi" || name == "Psi" || name == "Omega") {
    return 8.3;
  }
  return 7.5;
}

double WidthOf(const std::string& s) {
  double w = 0;
  for (std::size_t i = 0; i < s.size();) {
    const char ch = s[i];
    if (ch == '\\') {
      ++i;
      if (i < s.size() && !std::isalpha(static_cast<unsigned char>(s[i]))) {
        const char c = s[i++];
        w += c == ',' ? 1.7 : c == ';' ? 2.8 : c == ':' ? 2.2 : c == '!' ? -1.7 : c == '\\' ? 0 : 5;
        continue;
      }
      std::size_t j = i;
      while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
      const std::string name = s.substr(i, j - i);
      i = j;
      w += Command(name, s, i);
    } else if (ch == '^' || ch == '_') {
      ++i;
      w += 0.75 * WidthOf(Group(s, i));
    } else if (ch == '{' || ch == '}' || ch == ' ' || ch == '&' || ch == '\n') {
      ++i;
    } else if (ch == '+' || ch == '-') {
      w += 12.5;
      ++i;
    } else if (ch == '=' || ch == '<' || ch == '>') {
      w += 13.5;
      ++i;
    } else if (ch == '(' || ch == ')' || ch == '[' || ch == ']' || ch == '|') {
      w += 3.9;
      ++i;
    } else if (ch == ',' || ch == ';') {
      w += 4.5;
      ++i;
    } else if (std::isdigit(static_cast<unsigned char>(ch))) {
      w += 5.0;
      ++i;
    } else {
      // Computer Modern math italic at 10pt.
      static const double kLower[26] = {5.3, 4.3, 4.3, 5.2, 4.7, 4.9, 4.8, 5.8, 3.4, 4.1, 5.2, 3.0, 8.8,
                                        6.0, 4.9, 5.0, 4.5, 4.5, 4.7, 3.6, 5.7, 4.9, 7.2, 5.7, 4.9, 4.6};
      w += std::islower(static_cast<unsigned char>(ch)) ? kLower[ch - 'a'] : 7.8;
      ++i;
    }
  }
  return w;
}

// ---- line breaking ---------------------------------------------------------------------------

struct Piece {
  std::string pre;         // TeX before the form on the same line
  FormPtr form;            // may be null: the piece is pre + post only
  std::string post;        // TeX after the form
  std::string line_start;  // written before the piece when it starts a continuation line
  std::string Text() const { return pre + (form ? Tex(form) : "") + post; }
};

bool NeedsParens(const FormPtr& f) { return f->kind == FormKind::kSum || f->kind == FormKind::kNeg; }

// The terms of a sum as pieces, `open` before the first and `close` after the last.
std::vector<Piece> SumPieces(const FormPtr& sum, const std::string& open, const std::string& close,
                             const std::string& line_start) {
  std::vector<Piece> ps;
  for (std::size_t i = 0; i < sum->args.size(); ++i) {
    const FormPtr& t = sum->args[i];
    const bool neg = IsNeg(t);
    ps.push_back({i == 0 ? (neg ? "-" : "") : (neg ? "- " : "+ "), Positive(t), "", ""});
  }
  ps.front().pre = open + ps.front().pre;
  ps.front().line_start = line_start;
  ps.back().post += close;
  return ps;
}

// The pieces a piece breaks into; empty if it cannot break.
std::vector<Piece> Expand(const Piece& p, double width) {
  std::vector<Piece> out;
  if (!p.form) return out;
  const Form& f = *p.form;
  const auto sum_pieces = [&p](const FormPtr& sum, const std::string& open, const std::string& close) {
    return SumPieces(sum, p.pre + open, close + p.post, p.line_start);
  };
  switch (f.kind) {
    case FormKind::kSum: return sum_pieces(p.form, "", "");
    case FormKind::kNeg: {
      const FormPtr& x = f.args[0];
      if (NeedsParens(x)) return sum_pieces(x, "-\\Bigl(", "\\Bigr)");
      Piece q{p.pre + "-", x, p.post, p.line_start};
      out = Expand(q, width);
      return out;
    }
    case FormKind::kProduct: {
      // The coefficient, symbols and reciprocals stay in front; every other factor is a piece
      // of its own (a sum broken inside \Bigl( \Bigr)), continuation lines starting with \cdot.
      std::vector<FormPtr> head, rest;
      for (const FormPtr& x : f.args) {
        const bool reciprocal = x->kind == FormKind::kFraction && x->args[0]->kind == FormKind::kNumber &&
                                x->args[0]->value == 1 && Width(x) <= width / 2;
        (x->kind == FormKind::kNumber || IsSimple(x) || reciprocal ? head : rest).push_back(x);
      }
      if (rest.empty()) return out;
      std::string lead = p.pre + (head.empty() ? "" : Tex(Product(head)) + " ");
      for (std::size_t i = 0; i < rest.size(); ++i) {
        const FormPtr& x = rest[i];
        const std::string start = i == 0 ? p.line_start : "\\cdot ";
        if (x->kind == FormKind::kSum) {
          std::vector<Piece> ps = SumPieces(x, lead + "\\Bigl(", "\\Bigr)", start);
          out.insert(out.end(), ps.begin(), ps.end());
        } else {
          out.push_back({lead, x, "", start});
        }
        lead.clear();
      }
      out.back().post += p.post;
      return out;
    }
    case FormKind::kFraction: {
      const FormPtr& num = f.args[0];
      const FormPtr& den = f.args[1];
      if (Width(den) > width) {  // num (den)^{-1}, the denominator broken inside its parentheses
        if (num->kind == FormKind::kNumber && num->value == 1) {
          out.push_back({p.pre + "\\Bigl(", den, "\\Bigr)^{-1}" + p.post, p.line_start});
        } else {
          out.push_back({p.pre, num, "", p.line_start});
          out.push_back({"\\Bigl(", den, "\\Bigr)^{-1}" + p.post, "\\cdot "});
        }
        return out;
      }
      if (Width(num) <= width) return out;
      // 1/den times the numerator, which breaks.
      const std::string head = p.pre + "\\frac{1}{" + Tex(f.args[1]) + "}";
      if (num->kind == FormKind::kSum) {
        return sum_pieces(num, "\\frac{1}{" + Tex(f.args[1]) + "}\\Bigl(", "\\Bigr)");
      }
      Piece q{head + " ", num, p.post, p.line_start};
      out = Expand(q, width);
      return out;
    }
    case FormKind::kPower: {
      const FormPtr& b = f.args[0];
      if (b->kind == FormKind::kSum && f.value.is_pos_integer()) {
        return sum_pieces(b, "\\Bigl(", "\\Bigr)^{" + NumText(f.value) + "}");
      }
      if (!f.value.is_integer()) {  // a root: (x)^{p/q}, broken inside the parentheses
        const std::string e = "\\Bigr)^{" + NumText(f.value.numer()) + "/" + NumText(f.value.denom()) + "}";
        out.push_back({p.pre + "\\Bigl(", b, e + p.post, p.line_start});
      }
      return out;
    }
    case FormKind::kCall: {  // a long argument breaks inside big delimiters
      const FormPtr& a = f.args[0];
      if (Width(a) < 100) return out;
      std::string open = f.tex + "\\Bigl(", close = "\\Bigr)";
      if (f.tex == "|") {
        open = "\\Bigl|";
        close = "\\Bigr|";
      } else if (f.tex == "\\sqrt") {
        open = "\\Bigl(";
        close = "\\Bigr)^{1/2}";
      } else if (f.tex == "e") {
        open = "\\exp\\Bigl(";
      }
      out.push_back({p.pre + open, a, close + p.post, p.line_start});
      return out;
    }
    default: return out;
  }
}

}  // namespace

double TexWidth(const std::string& tex) { return WidthOf(tex); }

double Width(const FormPtr& f) { return WidthOf(Tex(f)); }

std::vector<std::string> Break(const FormPtr& f, double width) {
  std::deque<Piece> queue{{"", f, "", ""}};
  std::vector<std::string> lines;
  std::string cur;
  double cur_w = 0;
  while (!queue.empty()) {
    Piece p = queue.front();
    queue.pop_front();
    const std::string text = p.Text();
    const double w = TexWidth(text);
    if (cur_w + w <= width) {
      cur += (cur.empty() ? "" : " ") + text;
      cur_w += w;
      continue;
    }
    if (w > width) {
      std::vector<Piece> parts = Expand(p, width);
      if (!parts.empty()) {
        for (auto it = parts.rbegin(); it != parts.rend(); ++it) queue.push_front(*it);
        continue;
      }
    }
    if (!cur.empty()) {
      lines.push_back(cur);
      cur = p.line_start + text;
      cur_w = TexWidth(cur);
    } else {
      cur = text;
      cur_w = w;
    }
  }
  if (!cur.empty() || lines.empty()) lines.push_back(cur);
  return lines;
}

}  // namespace locogen::gen::latex
