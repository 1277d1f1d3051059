#include "printer.h"

#include <stdexcept>

#include "layout.h"

namespace locogen::gen::latex {
namespace {

using GiNaC::numeric;
using ir::Expr;

// A closed form is printed if its numerators' TeX is at most this long; the kernel's own form if
// its printed tree has at most kMaxPlainNodes nodes (kMaxPlainEntry per entry); anything larger
// is a straight-line program.
constexpr std::size_t kMaxClosedChars = 16000;
constexpr double kMaxPlainNodes = 2500;
constexpr double kMaxPlainEntry = 700;
// Blocks whose formulas' TeX is longer than this are set in \small.
constexpr std::size_t kSmallAbove = 2500;

// A block set in \small if scale says so.
std::string Small(const std::string& tex, double scale) {
  return scale < 1 ? "\\begingroup\\small\n" + tex + "\\par\\endgroup\n" : tex;
}

// The printer's own intermediates (named by the relations), with their symbols and how they are
// printed; the quantities' are the catalogue's.
struct Intermediate {
  const char* key;
  const char* symbol;
  std::uint32_t latex;  // LatexFlag
};
constexpr Intermediate kIntermediates[] = {
    {"latex:constraint-jacobian", "\\partial\\omega", kStackedByShape},
    {"latex:lagrangian-jacobian", "\\partial M", kStackedByShape},
    {"latex:christoffel", "\\Gamma", 0},
    {"latex:momentum-basis-jacobian", "\\partial E", kStackedByShape},
    {"latex:momentum-connection-jacobian", "\\partial\\Gamma", kRelationFirst | kStackedByShape},
};

const Intermediate* FindIntermediate(const std::string& key) {
  for (const Intermediate& i : kIntermediates) {
    if (key == i.key) return &i;
  }
  return nullptr;
}

// The LatexFlag flags of a quantity or intermediate.
std::uint32_t LatexFlags(const std::string& key) {
  if (const Intermediate* i = FindIntermediate(key)) return i->latex;
  return CatalogueIndex(key) >= 0 ? Declared(key).latex : 0;
}

}  // namespace

Printer::Printer(const DerivedModel& model)
    : m_(model), g_(model.graph()), vars_(VarNames::Of(*model.ctx)), plain_(g_, vars_) {
  readable_ = std::make_unique<ReadableForms>(m_, plain_, "\\det\\omega_g");
}

Printer::~Printer() = default;

std::string Printer::Symbol(const std::string& name) {
  if (const Intermediate* i = FindIntermediate(name)) return i->symbol;
  if (CatalogueIndex(name) >= 0) return Declared(name).symbol;
  return "\\mathrm{" + name + "}";
}

// ---- values ----------------------------------------------------------------------------------

std::optional<Printer::Value> Printer::Closed(const std::vector<Expr>& entries, const std::vector<Factor>& guard) {
  Value v;
  if (std::optional<Readable> r = readable_->Of(entries, guard)) {
    v.den = r->denominator;
    v.det_power = r->det_power;
    v.shown = r->numerators;
    for (std::size_t i = 0; i < entries.size(); ++i) v.entries.push_back(r->Entry(i));
    v.form = v.den ? "Closed form over a common denominator." : "Closed form.";
  } else {
    // Entry by entry (e.g. a bare angle next to trigonometric entries): each its own closed form,
    // or the kernel's form.
    if (entries.size() > 12) return std::nullopt;
    bool closed = false;
    for (Expr e : entries) {
      if (std::optional<Readable> one = readable_->Of({e}, guard, false)) {
        v.entries.push_back(one->Entry(0));
        closed = true;
      } else if (plain_.PrintedSize(e) <= kMaxPlainEntry) {
        v.entries.push_back(plain_.Of(e));
      } else {
        return std::nullopt;
      }
    }
    v.shown = v.entries;
    v.form = closed ? "Closed form, entry by entry." : "The kernel's IR.";
  }
  std::size_t chars = 0;
  for (const FormPtr& f : v.shown) chars += Tex(f).size();
  if (chars > kMaxClosedChars) return std::nullopt;
  return v;
}

Printer::Value Printer::Plain(const std::vector<Expr>& entries) {
  Value v;
  double total = 0, largest = 0;
  for (Expr e : entries) {
    const double n = plain_.PrintedSize(e);
    total += n;
    largest = std::max(largest, n);
  }
  if (total <= kMaxPlainNodes && largest <= kMaxPlainEntry) {
    for (Expr e : entries) v.entries.push_back(plain_.Of(e));
    v.shown = v.entries;
    v.form = "The kernel's IR.";
    return v;
  }
  IrForms local(g_, vars_);  // the temporaries' names belong to this program only
  Program p = MakeProgram(local, entries, "t", "t", next_temp_);
  next_temp_ += static_cast<int>(p.lines.size());
  v.program = std::move(p.lines);
  v.entries = p.roots;
  v.shown = p.roots;
  v.form = "Straight-line program of the kernel's IR.";
  return v;
}

// ---- displays --------------------------------------------------------------------------------

std::string Printer::Display(const std::string& symbol, const Value& v, int rows, int cols, const Stack& stack) {
  // Long blocks in \small.
  std::size_t chars = 0;
  for (const FormPtr& f : v.shown) chars += Tex(f).size();
  for (const Program::Line& l : v.program) chars += Tex(l.value).size();
  const double scale = chars > kSmallAbove ? kSmall : 1;
  std::string s;
  if (!v.program.empty()) {
    Align a(scale);
    for (const Program::Line& l : v.program) a.Add(Tex(l.name), l.value);
    s += a.Tex();
  }
  const int block_rows = rows / stack.blocks;
  const auto part = [&](int b) {
    return std::vector<FormPtr>(v.shown.begin() + b * block_rows * cols, v.shown.begin() + (b + 1) * block_rows * cols);
  };
  const auto lhs = [&](int b) { return stack.blocks > 1 ? stack.block_name(b + 1) : symbol; };
  std::string den;
  if (v.den) den = Tex(v.den);
  // Matrices as bmatrix where every block fits the line.
  if (block_rows * cols > 1) {
    std::string all;
    for (int b = 0; b < stack.blocks; ++b) {
      const std::string d =
          MatrixDisplay(lhs(b), v.den ? "\\frac{1}{" + den + "}" : "", part(b), block_rows, cols, scale);
      if (d.empty()) {
        all.clear();
        break;
      }
      all += d;
    }
    if (!all.empty()) return Small(s + all, scale);
  }
  // Else entry by entry; a long denominator other than det(omega_g) is named first.
  if (v.den && v.det_power == 0 && Width(v.den) > 60) {
    const std::string name = "\\Delta_{" + symbol + "}";
    Align a(scale);
    a.Add(name, v.den);
    s += "With\n" + a.Tex();
    den = name;
  }
  const FormPtr den_atom = v.den ? Atom(den, "") : nullptr;
  const auto rhs = [&](const FormPtr& f) -> FormPtr {
    return den_atom ? Product({Fraction(Number(1), den_atom), f}) : f;
  };
  for (int b = 0; b < stack.blocks; ++b) {
    const std::vector<FormPtr> p = part(b);
    if (block_rows * cols == 1) {
      Align a(scale);
      a.Add(lhs(b), rhs(p[0]));
      s += a.Tex();
      continue;
    }
    const EntryName name = stack.entry_name
                               ? EntryName([&stack, b](int i, int j) { return stack.entry_name(b + 1, i, j); })
                               : Indexed(lhs(b), block_rows, cols);
    s += EntryList(name, p, block_rows, cols, rhs, scale);
  }
  return Small(s, scale);
}

void Printer::SetValue(Item* item, Value v, const std::string& symbol, const Stack& stack) {
  item->out.form = v.form;
  item->display = Display(symbol, v, item->out.rows, item->out.cols, stack);
  item->out.tex = v.form + "\n" + item->display;
  if (v.det_power && !det_named_) {  // the first quantity over det(omega_g) says what it is
    det_named_ = true;
    const FormPtr det = plain_.Of(m_.determinant_expr);
    if (Width(det) < 300) {
      item->out.tex += "where $\\det\\omega_g = " + Tex(det) + "$ is the constraint determinant (below).\n\n";
    } else {
      Align a;
      a.Add("\\det\\omega_g", det);
      item->out.tex += "where $\\det\\omega_g$ is the constraint determinant (below),\n" + a.Tex();
    }
  }
  for (const Program::Line& l : v.program) item->out.definitions.push_back({Twin(l.name), Twin(l.value)});
  for (const FormPtr& f : v.entries) {
    item->out.entry_tex.push_back(Tex(f));
    item->out.entry_twins.push_back(Twin(f));
  }
  item->value = std::move(v);
}

// ---- items -----------------------------------------------------------------------------------

Printer::Item& Printer::Get(const std::string& key) {
  auto it = items_.find(key);
  if (it == items_.end()) it = items_.emplace(key, std::make_unique<Item>(Build(key))).first;
  return *it->second;
}

Printer::Item Printer::Build(const std::string& key) {
  const Context& ctx = *m_.ctx;
  const int s = ctx.shape_dim();
  Item item;
  item.out.key = key;
  std::vector<Expr> entries;
  std::vector<Factor> guard;
  Stack stack;
  const std::string symbol = Symbol(key);
  if (const Quantity* q = m_.Find(key)) {
    item.out.kernel = key;
    item.out.rows = q->rows;
    item.out.cols = q->cols;
    entries = q->entries;
    guard = q->guard;
  } else if (key == "latex:constraint-jacobian") {
    const Quantity& w = *m_.Find(QuantityId::kConstraintMatrix);
    item.out.rows = w.rows * s;
    item.out.cols = w.cols;
    for (int i = 0; i < s; ++i) {
      for (Expr e : w.entries) entries.push_back(g_.Diff(g_.Substitute(e, ctx.ThetaVar(), g_.Int(0)), ctx.ShapeVar(i)));
    }
  } else if (key == "latex:lagrangian-jacobian") {
    const Quantity& l = *m_.Find(QuantityId::kLagrangianMatrix);
    item.out.rows = l.rows * s;
    item.out.cols = l.cols;
    guard = l.guard;
    for (int i = 0; i < s; ++i) {
      for (Expr e : l.entries) entries.push_back(g_.Diff(e, ctx.ShapeVar(i)));
    }
  } else if (key == "latex:momentum-basis-jacobian" || key == "latex:momentum-connection-jacobian") {
    const Quantity& e = *m_.Find(key == "latex:momentum-basis-jacobian" ? "momentum-basis" : "momentum-connection");
    item.out.rows = e.rows * s;
    item.out.cols = e.cols;
    guard = e.guard;
    for (int i = 0; i < s; ++i) {
      for (Expr x : e.entries) entries.push_back(g_.Diff(x, ctx.ShapeVar(i)));
    }
  } else if (key == "latex:christoffel") {
    const Quantity& j = *m_.Find(QuantityId::kMassMatrixJacobian);
    item.out.rows = s * s;
    item.out.cols = s;
    guard = j.guard;
    const auto d = [&](int i, int a, int b) { return j.entries[static_cast<std::size_t>((s * i + a) * s + b)]; };
    for (int k = 0; k < s; ++k) {
      for (int i = 0; i < s; ++i) {
        for (int jj = 0; jj < s; ++jj) {
          entries.push_back(g_.Mul(g_.Const(numeric(1, 2)), g_.Add({d(jj, k, i), d(i, k, jj), g_.Neg(d(k, i, jj))})));
        }
      }
    }
  } else {
    throw std::logic_error("latex: unknown item " + key);
  }
  // Stacked displays: one block per shape variable, named by the symbol after "\\partial".
  const std::uint32_t flags = LatexFlags(key);
  if (s > 0 && (flags & kStackedByShape) != 0) {
    std::string base = symbol.substr(std::string("\\partial").size());
    if (!base.empty() && base[0] == ' ') base.erase(0, 1);
    stack.blocks = s;
    stack.block_name = [base](int i) { return "\\partial_{" + std::to_string(i) + "} " + base; };
    stack.entry_name = [base, rows = item.out.rows / s, cols = item.out.cols](int b, int i, int j) {
      return "(\\partial_{" + std::to_string(b) + "} " + base + ")" + EntryIndex(rows, cols, i, j);
    };
  } else if (key == "latex:christoffel" && s > 0) {
    stack.blocks = s;
    stack.block_name = [](int k) { return "\\Gamma_{" + std::to_string(k) + "}"; };
    stack.entry_name = [](int k, int i, int j) {
      return "\\Gamma_{" + std::to_string(k) + std::to_string(i) + std::to_string(j) + "}";
    };
  }
  // Quantities that are a short formula in others are printed in their terms; the rest in the
  // first form that is short enough.
  if ((flags & kRelationFirst) != 0 && Relation(key, &item)) return item;
  if (entries.empty()) throw std::logic_error("latex: no entries for " + key);
  if (key == "constraint-determinant") {  // factored, as the kernel has it; then in full angles
    SetValue(&item, Plain(entries), symbol, stack);
    std::optional<Readable> full = readable_->Of(entries, guard, false);
    if (full && Twin(full->Entry(0)) != item.out.entry_twins[0]) {
      Item alt;
      alt.out.key = "latex:determinant-full-angle";
      alt.out.kernel = key;
      alt.out.form = "Closed form.";
      alt.out.entry_tex = {Tex(full->Entry(0))};
      alt.out.entry_twins = {Twin(full->Entry(0))};
      Align a;
      a.Add(symbol, full->Entry(0));
      alt.display = "In full angles:\n" + a.Tex();
      alt.out.tex = alt.display;
      item.display += alt.display;
      item.out.tex += alt.display;
      const std::string alt_key = alt.out.key;
      items_.emplace(alt_key, std::make_unique<Item>(std::move(alt)));
      item.uses.push_back(alt_key);
      printed_.insert(alt_key);
    }
    return item;
  }
  if (std::optional<Value> c = Closed(entries, guard)) {
    SetValue(&item, std::move(*c), symbol, stack);
    return item;
  }
  if (Relation(key, &item)) return item;
  SetValue(&item, Plain(entries), symbol, stack);
  return item;
}

std::string Printer::Uses(const std::vector<std::string>& keys) {
  std::string s;
  for (const std::string& u : keys) {
    if (printed_.count(u)) continue;
    if (u.rfind("latex:", 0) != 0) {  // a quantity the document prints further on: here instead
      s += Block(u);
      continue;
    }
    Item& it = Get(u);
    printed_.insert(u);
    s += "\\emph{Where} $" + Symbol(u) + "$: " + it.out.tex;
    order_.push_back(u);
    s += Uses(it.uses);
  }
  return s;
}

std::string Printer::Block(const std::string& name) {
  const Quantity* q = m_.Find(name);
  if (!q) return "";
  if (printed_.count(name)) {
    return shown_early_.count(name) ? "(\\texttt{" + name + "}, $" + Symbol(name) + "$, is printed above.)\n\n" : "";
  }
  Item& it = Get(name);
  printed_.insert(name);
  order_.push_back(name);
  if (!block_open_.empty()) shown_early_.insert(name);
  block_open_.push_back(name);
  // The markers delimit the block for tools (the report's formulas, cli/src/report/formulas.h).
  std::string s = "% locogen-begin " + name + "\n\\paragraph{\\texttt{" + name + "}} $" + Symbol(name) + "$" +
                  (q->has_kernel() ? ", kernel \\texttt{" + q->function + "}" : "") + ". " + it.out.tex;
  for (const std::string& u : it.uses) {
    if (u == "latex:determinant-full-angle") order_.push_back(u);  // printed inside the block
  }
  s += Uses(it.uses) + "% locogen-end " + name + "\n";
  block_open_.pop_back();
  return s;
}

std::string Printer::Standalone(const std::string& name) {
  const Quantity* q = m_.Find(name);
  if (!q) throw std::out_of_range("unknown quantity '" + name + "'");
  Item& it = Get(name);
  // On its own: every intermediate it names is printed again.
  const std::set<std::string> printed = printed_, early = shown_early_;
  const std::vector<std::string> order = order_;
  printed_ = {name};
  block_open_.push_back(name);
  std::string s = "% " + name + " (" + it.out.form + ")\n" + it.display + Uses(it.uses);
  block_open_.pop_back();
  printed_ = printed;
  shown_early_ = early;
  order_ = order;
  return s;
}

std::string Printer::EntryBlock(const std::string& name, int row, int col) {
  const Quantity* q = m_.Find(name);
  if (!q) throw std::out_of_range("unknown quantity '" + name + "'");
  if (row < 1 || col < 1 || row > q->rows || col > q->cols) {
    throw std::out_of_range("quantity '" + name + "' is " + std::to_string(q->rows) + " x " + std::to_string(q->cols) +
                            ": it has no entry " + std::to_string(row) + "," + std::to_string(col));
  }
  if (!q->has_kernel()) return Standalone(name);  // computed from another kernel's output
  const std::size_t idx = static_cast<std::size_t>((row - 1) * q->cols + col - 1);
  const Item& it = Get(name);
  // As the document prints it; an entry of a quantity printed through intermediates on its own.
  Value v;
  if (!it.value.entries.empty()) {
    v = it.value;
    v.shown = {it.value.shown[idx]};
    v.entries = {it.value.entries[idx]};
  } else {
    const std::vector<Expr> one{q->entries[idx]};
    std::optional<Value> closed = Closed(one, q->guard);
    v = closed ? std::move(*closed) : Plain(one);
  }
  return "% " + name + ", entry " + std::to_string(row) + "," + std::to_string(col) + " (" + v.form + ")\n" +
         Display(Symbol(name) + EntryIndex(q->rows, q->cols, row, col), v, 1, 1, Stack());
}

std::string Printer::DisplayOf(const std::string& key) { return m_.Find(key) ? Get(key).display : ""; }

std::vector<LatexItem> Printer::Items() const {
  std::vector<LatexItem> out;
  for (const std::string& k : order_) out.push_back(items_.at(k)->out);
  return out;
}

}  // namespace locogen::gen::latex
