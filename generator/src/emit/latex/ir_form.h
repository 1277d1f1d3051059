// IR -> Form, as the kernel computes it: the IR's canonical operand order, rational coefficients
// and powers collected into one fraction per product (identical factors cancelled), half angles
// as \sin\frac{a}{2}. And the numbered straight-line program of a DAG (shared subexpressions
// named t_1, t_2, ... in post-order). Internal to the LaTeX emitter.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "form.h"
#include "locogen/ir/expr.h"
#include "locogen/symbolic/context.h"

namespace locogen::gen::latex {

/// The TeX and twin name of every kernel input variable: TeX from the spec, twin "v<index>".
struct VarNames {
  std::vector<std::string> tex;
  std::vector<std::string> twin;
  static VarNames Of(const Context& ctx);
};

class IrForms {
 public:
  /// `g` is a scratch copy of the model's graph (the printer interns the negations it prints).
  IrForms(ir::Graph& g, const VarNames& vars) : g_(g), vars_(vars) {}

  /// The form of e. Nodes in `named` print as their atom (a straight-line program's temporaries).
  FormPtr Of(ir::Expr e);

  /// Names a node: it prints as `atom` from now on (name nodes before printing their ancestors).
  void Name(ir::Expr e, FormPtr atom);

  /// Tree size of e as printed (named nodes count 1).
  double PrintedSize(ir::Expr e);

  ir::Graph& graph() { return g_; }
  const VarNames& vars() const { return vars_; }
  FormPtr Var(int v) const {
    return Atom(vars_.tex[static_cast<std::size_t>(v)], vars_.twin[static_cast<std::size_t>(v)]);
  }

 private:
  FormPtr Build(ir::Expr e);
  FormPtr TrigArg(ir::Expr arg);
  void Collect(ir::Expr e, long k, GiNaC::numeric* c, std::vector<std::pair<ir::Expr, long>>* num,
               std::vector<std::pair<ir::Expr, long>>* den);

  ir::Graph& g_;
  const VarNames& vars_;
  std::unordered_map<ir::Expr, FormPtr> memo_;
  std::unordered_map<ir::Expr, FormPtr> named_;
  std::unordered_map<ir::Expr, double> size_;
};

/// A numbered straight-line program for some roots: definitions t_k = ... in order, then the roots
/// in terms of them.
struct Program {
  struct Line {
    FormPtr name;  ///< the atom t_{k}
    FormPtr value;
  };
  std::vector<Line> lines;
  std::vector<FormPtr> roots;
};

/// Temporaries: every node with more than one use that is not tiny, and every node whose printed
/// tree would exceed `max_size` (so that every line stays short). `prefix` is the TeX name of the
/// temporaries (numbered from `first`); their twin names are "<twin_prefix><k>".
Program MakeProgram(IrForms& forms, const std::vector<ir::Expr>& roots, const std::string& prefix,
                    const std::string& twin_prefix, int first = 1, double max_size = 60);

}  // namespace locogen::gen::latex
