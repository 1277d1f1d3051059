// The printer of quantities: for each quantity of a model (and each named intermediate a relation
// uses), which form it is printed in (latex_emitter.h), its block of TeX and its twin. The
// document (emit/latex_emitter.cpp) asks for blocks in document order; intermediates are printed
// in the block of the first quantity that names them. Internal to the LaTeX emitter.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "form.h"
#include "ir_form.h"
#include "locogen/emit/latex_emitter.h"
#include "locogen/pipeline/derived_model.h"
#include "readable.h"

namespace locogen::gen::latex {

/// How a matrix is stacked for display: `blocks` blocks of rows / blocks rows, the b-th named
/// block_name(b) (1-based), e.g. the derivatives d_i K of body-velocity-matrix-jacobian.
struct Stack {
  int blocks = 1;
  std::function<std::string(int)> block_name;
  /// Entry (i, j) of block b: the left-hand side in an entry list.
  std::function<std::string(int b, int i, int j)> entry_name;
};

class Printer {
 public:
  explicit Printer(const DerivedModel& model);
  ~Printer();

  /// The block of catalogue quantity `name` (empty if the model does not have it), with the
  /// intermediates it names that are not printed yet.
  std::string Block(const std::string& name);
  /// A quantity's displays on their own (with the intermediates it names), for `locogen latex`.
  std::string Standalone(const std::string& name);
  /// The TeX of one entry (1-based) of a quantity, as one display.
  std::string EntryBlock(const std::string& name, int row, int col);
  /// The short TeX symbol of a quantity in the document ("K", "\\tilde M").
  static std::string Symbol(const std::string& name);

  /// The displays of a quantity's block without the sentence on its form (built if needed, not
  /// marked printed); "" if the model does not have it.
  std::string DisplayOf(const std::string& key);

  /// Whether the block of `key` has been printed (in its own block or inside another's).
  bool Printed(const std::string& key) const { return printed_.count(key) != 0; }

  /// Every item printed so far, in document order.
  std::vector<LatexItem> Items() const;

  const DerivedModel& model() const { return m_; }

 private:
  struct Item;
  struct Value;
  Item& Get(const std::string& key);
  Item Build(const std::string& key);
  std::optional<Value> Closed(const std::vector<ir::Expr>& entries, const std::vector<Factor>& guard);
  Value Plain(const std::vector<ir::Expr>& entries);
  std::string Display(const std::string& symbol, const Value& v, int rows, int cols, const Stack& stack);
  void SetValue(Item* item, Value v, const std::string& symbol, const Stack& stack);
  bool Relation(const std::string& key, Item* item);
  std::string Uses(const std::vector<std::string>& keys);

  const DerivedModel& m_;
  ir::Graph g_;
  VarNames vars_;
  IrForms plain_;
  std::unique_ptr<ReadableForms> readable_;
  std::map<std::string, std::unique_ptr<Item>> items_;
  std::vector<std::string> order_;  // keys in the order their blocks were printed
  std::set<std::string> printed_;
  std::vector<std::string> block_open_;  // blocks being printed (the innermost last)
  std::set<std::string> shown_early_;    // quantities printed inside another's block
  int next_temp_ = 1;
  bool det_named_ = false;
};

// How a quantity is printed entry by entry, and a printed item (printer.cpp, relations.cpp).
struct Printer::Value {
  std::string form;  // the sentence saying how it is printed
  FormPtr den;       // the common denominator of a closed form
  int det_power = 0;
  std::vector<FormPtr> shown;    // what the display shows: numerators (over den) or values
  std::vector<FormPtr> entries;  // each entry's printed value
  std::vector<Program::Line> program;
};

struct Printer::Item {
  LatexItem out;
  std::string display;            // out.tex without the sentence on its form
  std::vector<std::string> uses;  // what a relation names
  Value value;                    // printed entry by entry: how
};

}  // namespace locogen::gen::latex
