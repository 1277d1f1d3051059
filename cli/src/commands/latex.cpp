// `locogen latex (--model NAME | --spec SPEC) --quantity Q [--entry i,j]`: the LaTeX of one
// quantity, as the model's document prints it (with the intermediates it is written in), or of one
// of its entries (1-based), on stdout, for pasting into a paper (amsmath).
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "locogen/emit/latex_emitter.h"
#include "locogen/driver/pipeline.h"
#include "locogen/models/builtin.h"
#include "locogen/spec/spec_parser.h"

namespace locogen::cli {
namespace {

// "i,j" (1-based); a column vector's entry may be given as "i".
std::pair<int, int> Entry(const std::string& text, const gen::Quantity& q) {
  const std::vector<double> v = ParseList(text, "--entry");
  const bool vector = q.cols == 1 && v.size() == 1;
  if ((v.size() != 2 && !vector) || v[0] != static_cast<int>(v[0]) ||
      (v.size() == 2 && v[1] != static_cast<int>(v[1]))) {
    throw UsageError("--entry expects ROW,COL (1-based), got '" + text + "'");
  }
  const int row = static_cast<int>(v[0]), col = vector ? 1 : static_cast<int>(v[1]);
  if (row < 1 || row > q.rows || col < 1 || col > q.cols) {
    throw UsageError("quantity '" + q.name + "' is " + std::to_string(q.rows) + " x " + std::to_string(q.cols) +
                     ": it has no entry " + text);
  }
  return {row, col};
}

}  // namespace

CLI::App* AddLatexCommand(CLI::App& app, LatexArgs& args) {
  CLI::App* latex = app.add_subcommand("latex", "the LaTeX of one quantity (or entry) as the document prints it");
  AddModelOptions(latex, args.model, args.spec);
  latex->add_option("--quantity", args.quantity, "quantity name (locogen models lists them)")->required();
  latex->add_option("--entry", args.entry, "ROW,COL of one entry, 1-based");
  return latex;
}

int RunLatex(const LatexArgs& a) {
  if (a.model.empty() == a.spec.empty()) throw UsageError("give exactly one of --model NAME or --spec SPEC");
  gen::DerivedModel m;
  if (!a.spec.empty()) {
    m = gen::DeriveSpecFile(a.spec);
  } else {
    Open(a.model, "");  // unknown names fail as in every other command
    const runtime::ModelInfo& info = *runtime::FindModel(models::BuiltinModels(), a.model);
    m = gen::Derive(gen::ParseSpecText(info.spec_text, "models/" + a.model + ".yaml"));
  }
  // The singular set, as eval has it: the document's list of conditions (no entries).
  const bool singular_set = a.quantity == kSingularSet && m.Find(gen::QuantityId::kConstraintDeterminant) != nullptr;
  if (singular_set) {
    if (!a.entry.empty()) throw UsageError("quantity 'singular-set' is a list of conditions: it has no --entry");
    std::cout << gen::SingularSetTex(m);
    return 0;
  }
  const gen::Quantity* q = m.Find(a.quantity);
  if (q == nullptr) {
    std::vector<std::string> names;
    for (const gen::Quantity& d : m.quantities) names.push_back(d.name);
    if (m.Find(gen::QuantityId::kConstraintDeterminant) != nullptr) names.push_back(kSingularSet);
    throw UsageError("unknown quantity '" + a.quantity + "' for model " + m.spec->name + " (" + Join(names) + ")");
  }
  const auto [row, col] = a.entry.empty() ? std::pair<int, int>{0, 0} : Entry(a.entry, *q);
  std::cout << gen::LatexOfQuantity(m, a.quantity, row, col);
  return 0;
}

}  // namespace locogen::cli
