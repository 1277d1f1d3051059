// The construction of forms (light simplification: flattening, 0 and 1, signs) and their rendering
// in TeX and in GiNaC's input syntax, the twin (form.h). Width and line breaks: form_break.cpp.
#include "form.h"

#include <cctype>
#include <sstream>

namespace locogen::gen::latex {
namespace {

using GiNaC::numeric;

FormPtr Make(Form f) { return std::make_shared<const Form>(std::move(f)); }

bool IsCallLike(const FormPtr& f) {
  return f->kind == FormKind::kCall || (f->kind == FormKind::kPower && f->args[0]->kind == FormKind::kCall);
}

// An atom that prints as one symbol (a letter or command, optionally with a subscript or an
// accent): it takes an exponent without parentheses.
bool SymbolTex(const std::string& tex) {
  std::size_t i = 0;
  if (tex.rfind("\\dot{", 0) == 0 || tex.rfind("\\ddot{", 0) == 0 || tex.rfind("\\tilde{", 0) == 0) {
    i = tex.find('{');
    int depth = 0;
    for (; i < tex.size(); ++i) {
      if (tex[i] == '{') ++depth;
      if (tex[i] == '}' && --depth == 0) break;
    }
    ++i;
  } else if (i < tex.size() && tex[i] == '\\') {
    ++i;
    while (i < tex.size() && std::isalpha(static_cast<unsigned char>(tex[i]))) ++i;
  } else if (i < tex.size() && std::isalpha(static_cast<unsigned char>(tex[i]))) {
    ++i;
  } else {
    return false;
  }
  if (i == tex.size()) return true;
  if (tex[i] != '_') return false;
  ++i;
  if (i < tex.size() && tex[i] == '{') {
    int depth = 0;
    for (; i < tex.size(); ++i) {
      if (tex[i] == '{') ++depth;
      if (tex[i] == '}' && --depth == 0) break;
    }
    return i + 1 == tex.size();
  }
  return i + 1 == tex.size();
}

// Renders f and reports its precedence: 0 sum or negation, 1 product, 2 primary.
std::string Render(const FormPtr& f, int* prec);

std::string Wrap(const FormPtr& f, int min_prec) {
  int p;
  const std::string s = Render(f, &p);
  return p < min_prec ? "\\left(" + s + "\\right)" : s;
}

std::string CallArg(const FormPtr& arg) {
  if (arg->kind == FormKind::kFraction) return Render(arg, nullptr);
  if (arg->kind == FormKind::kAtom) return " " + arg->tex;
  if (arg->kind == FormKind::kProduct && arg->args.size() == 2 && arg->args[0]->kind == FormKind::kNumber &&
      arg->args[0]->value.is_integer() && arg->args[1]->kind == FormKind::kAtom) {
    return " " + Render(arg, nullptr);  // \cos 2 \alpha
  }
  return "\\left(" + Render(arg, nullptr) + "\\right)";
}

std::string RenderCall(const std::string& name, const FormPtr& arg, const std::string& power) {
  if (name == "\\sqrt") return "\\sqrt{" + Render(arg, nullptr) + "}" + power;
  if (name == "|") return "\\left|" + Render(arg, nullptr) + "\\right|" + power;
  if (name == "e") return "e^{" + Render(arg, nullptr) + "}";
  return name + power + CallArg(arg);
}

std::string RenderProduct(const Form& f) {
  numeric c = 1;
  std::vector<FormPtr> simple, rest, below;  // below: denominators of reciprocal factors 1/x
  for (const FormPtr& a : f.args) {
    if (a->kind == FormKind::kNumber) {
      c *= a->value;
    } else if (a->kind == FormKind::kFraction && a->args[0]->kind == FormKind::kNumber && a->args[0]->value == 1) {
      below.push_back(a->args[1]);
    } else if (IsSimple(a)) {
      simple.push_back(a);
    } else {
      rest.push_back(a);
    }
  }
  const auto join = [](const std::vector<FormPtr>& fs) {
    std::string s;
    for (const FormPtr& x : fs) s += (s.empty() ? "" : " ") + Wrap(x, 1);
    return s;
  };
  // Over reciprocal factors, calls and powers of calls go into the numerator too (\frac{\sin a}{4 b}).
  bool calls_only = !below.empty() && !rest.empty();
  for (const FormPtr& x : rest) calls_only = calls_only && IsCallLike(x);
  if (calls_only) {
    simple.insert(simple.end(), rest.begin(), rest.end());
    rest.clear();
  }
  std::string head = join(simple);
  if (c.denom() != 1 || !below.empty()) {
    const std::string top =
        (c.numer() == 1 && !head.empty() ? "" : NumText(c.numer()) + (head.empty() ? "" : " ")) + head;
    std::string bottom = c.denom() == 1 ? "" : NumText(c.denom());
    for (const FormPtr& b : below) bottom += (bottom.empty() ? "" : " ") + Wrap(b, 1);
    head = "\\frac{" + top + "}{" + bottom + "}";
  } else if (c != 1) {
    head = NumText(c) + (head.empty() ? "" : " " + head);
  }
  const std::string tail = join(rest);
  return head.empty() ? tail : tail.empty() ? head : head + " " + tail;
}

std::string Render(const FormPtr& f, int* prec) {
  int dummy;
  int& p = prec ? *prec : dummy;
  switch (f->kind) {
    case FormKind::kNumber:
      p = 2;
      if (f->value.is_integer()) return NumText(f->value);
      return "\\frac{" + NumText(f->value.numer()) + "}{" + NumText(f->value.denom()) + "}";
    case FormKind::kAtom: p = 2; return f->tex;
    case FormKind::kNeg: p = 0; return "-" + Wrap(f->args[0], 1);
    case FormKind::kSum: {
      p = 0;
      std::string s;
      for (std::size_t i = 0; i < f->args.size(); ++i) {
        const FormPtr& t = f->args[i];
        const bool neg = IsNeg(t);
        const std::string body = Wrap(Positive(t), 1);
        s += i == 0 ? (neg ? "-" : "") + body : (neg ? " - " : " + ") + body;
      }
      return s;
    }
    case FormKind::kProduct: {
      p = 1;
      if (f->args.size() == 1) return Render(f->args[0], &p);
      return RenderProduct(*f);
    }
    case FormKind::kFraction:
      p = 2;
      return "\\frac{" + Render(f->args[0], nullptr) + "}{" + Render(f->args[1], nullptr) + "}";
    case FormKind::kPower: {
      p = 2;
      const FormPtr& b = f->args[0];
      const numeric& k = f->value;
      if (k == numeric(1, 2)) return "\\sqrt{" + Render(b, nullptr) + "}";
      if (k.is_negative()) return "\\frac{1}{" + Render(Power(b, -k), nullptr) + "}";
      const std::string e = "^{" + (k.is_integer() ? NumText(k) : Render(Number(k), nullptr)) + "}";
      if (b->kind == FormKind::kCall && b->tex != "e") return RenderCall(b->tex, b->args[0], e);
      int bp;
      const std::string base = Render(b, &bp);
      const bool paren = bp < 2 || b->kind == FormKind::kFraction || b->kind == FormKind::kPower ||
                         (b->kind == FormKind::kNumber && !b->value.is_integer()) ||
                         (b->kind == FormKind::kAtom && !SymbolTex(b->tex));
      return (paren ? "\\left(" + base + "\\right)" : base) + e;
    }
    case FormKind::kCall: p = 2; return RenderCall(f->tex, f->args[0], "");
  }
  return "";
}

}  // namespace

std::string NumText(const numeric& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool IsSimple(const FormPtr& f) {
  return f->kind == FormKind::kAtom ||
         (f->kind == FormKind::kPower && f->args[0]->kind == FormKind::kAtom && f->value.is_pos_integer());
}

FormPtr Number(const numeric& v) {
  if (v.is_negative()) return Neg(Number(-v));
  Form f;
  f.kind = FormKind::kNumber;
  f.value = v;
  return Make(std::move(f));
}

FormPtr Atom(std::string tex, std::string twin) {
  Form f;
  f.kind = FormKind::kAtom;
  f.tex = std::move(tex);
  f.twin = std::move(twin);
  return Make(std::move(f));
}

FormPtr Neg(FormPtr a) {
  if (a->kind == FormKind::kNeg) return a->args[0];
  if (IsZero(a)) return a;
  Form f;
  f.kind = FormKind::kNeg;
  f.args = {std::move(a)};
  return Make(std::move(f));
}

FormPtr Sum(std::vector<FormPtr> terms) {
  std::vector<FormPtr> flat;
  for (FormPtr& t : terms) {
    if (IsZero(t)) continue;
    if (t->kind == FormKind::kSum) {
      flat.insert(flat.end(), t->args.begin(), t->args.end());
    } else if (t->kind == FormKind::kNeg && t->args[0]->kind == FormKind::kSum) {
      for (const FormPtr& x : t->args[0]->args) flat.push_back(Neg(x));
    } else {
      flat.push_back(std::move(t));
    }
  }
  if (flat.empty()) return Number(0);
  if (flat.size() == 1) return flat[0];
  Form f;
  f.kind = FormKind::kSum;
  f.args = std::move(flat);
  return Make(std::move(f));
}

FormPtr Product(std::vector<FormPtr> factors) {
  numeric c = 1;
  bool negative = false;
  std::vector<FormPtr> plain, calls;
  for (FormPtr& x : factors) {
    if (x->kind == FormKind::kNeg) {
      negative = !negative;
      x = x->args[0];
    }
    if (x->kind == FormKind::kNumber) {
      c *= x->value;
    } else if (x->kind == FormKind::kProduct) {
      for (const FormPtr& y : x->args) {
        if (y->kind == FormKind::kNumber) {
          c *= y->value;
        } else {
          (IsCallLike(y) ? calls : plain).push_back(y);
        }
      }
    } else {
      (IsCallLike(x) ? calls : plain).push_back(x);
    }
  }
  if (c.is_zero()) return Number(0);
  std::vector<FormPtr> all;
  if (c != 1) all.push_back(Number(c));
  all.insert(all.end(), plain.begin(), plain.end());
  all.insert(all.end(), calls.begin(), calls.end());
  FormPtr out;
  if (all.empty()) {
    out = Number(1);
  } else if (all.size() == 1) {
    out = all[0];
  } else {
    Form f;
    f.kind = FormKind::kProduct;
    f.args = std::move(all);
    out = Make(std::move(f));
  }
  return negative ? Neg(out) : out;
}

FormPtr Fraction(FormPtr num, FormPtr den) {
  if (IsZero(num)) return num;
  if (num->kind == FormKind::kNeg) return Neg(Fraction(num->args[0], std::move(den)));
  if (den->kind == FormKind::kNeg) return Neg(Fraction(std::move(num), den->args[0]));
  if (den->kind == FormKind::kNumber && den->value == 1) return num;
  Form f;
  f.kind = FormKind::kFraction;
  f.args = {std::move(num), std::move(den)};
  return Make(std::move(f));
}

FormPtr Power(FormPtr base, const numeric& exponent) {
  if (exponent == 1) return base;
  if (exponent.is_zero()) return Number(1);
  if (base->kind == FormKind::kNumber) {
    if (exponent.is_integer()) return Number(GiNaC::pow(base->value, exponent));
  }
  if (base->kind == FormKind::kNeg && exponent.is_integer()) {
    const FormPtr p = Power(base->args[0], exponent);
    return exponent.is_even() ? p : Neg(p);
  }
  Form f;
  f.kind = FormKind::kPower;
  f.value = exponent;
  f.args = {std::move(base)};
  return Make(std::move(f));
}

FormPtr Call(std::string tex, std::string twin, FormPtr arg) {
  Form f;
  f.kind = FormKind::kCall;
  f.tex = std::move(tex);
  f.twin = std::move(twin);
  f.args = {std::move(arg)};
  return Make(std::move(f));
}

bool IsNeg(const FormPtr& f) { return f->kind == FormKind::kNeg; }

bool IsZero(const FormPtr& f) { return f->kind == FormKind::kNumber && f->value.is_zero(); }

FormPtr Positive(const FormPtr& f) { return IsNeg(f) ? f->args[0] : f; }

std::string Tex(const FormPtr& f) { return Render(f, nullptr); }

std::string Twin(const FormPtr& f) {
  switch (f->kind) {
    case FormKind::kNumber: return f->value.is_integer() ? NumText(f->value) : "(" + NumText(f->value) + ")";
    case FormKind::kAtom: return f->twin;
    case FormKind::kNeg: return "(-" + Twin(f->args[0]) + ")";
    case FormKind::kSum:
    case FormKind::kProduct: {
      std::string s = "(";
      for (std::size_t i = 0; i < f->args.size(); ++i) {
        s += (i ? (f->kind == FormKind::kSum ? "+" : "*") : "") + Twin(f->args[i]);
      }
      return s + ")";
    }
    case FormKind::kFraction: return "(" + Twin(f->args[0]) + "/" + Twin(f->args[1]) + ")";
    case FormKind::kPower: return "(" + Twin(f->args[0]) + "^(" + NumText(f->value) + "))";
    case FormKind::kCall: return f->twin + "(" + Twin(f->args[0]) + ")";
  }
  return "";
}

}  // namespace locogen::gen::latex
