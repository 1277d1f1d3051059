#include "locogen/driver/pipeline.h"

#include <sstream>

#include "locogen/core/sha256.h"
#include "locogen/emit/cpp_emitter.h"
#include "locogen/emit/latex_emitter.h"
#include "locogen/ir/text.h"
#include "locogen/spec/spec_parser.h"

namespace locogen::gen {

DerivedModel DeriveSpecFile(const std::string& spec_path, const DeriveOptions& options) {
  return Derive(ParseSpecFile(spec_path), options);
}

DerivedModel DeriveGeometrySpecFile(const std::string& spec_path) { return DeriveGeometry(ParseSpecFile(spec_path)); }

namespace {

EmitOptions Options(const DerivedModel& model, const std::string& display_path) {
  EmitOptions options;
  options.spec_path = display_path;
  options.spec_sha256 = Sha256Hex(model.spec->source_text);
  return options;
}

}  // namespace

void EmitModel(const DerivedModel& model, const std::string& display_path, OutputSink& sink) {
  const EmitOptions options = Options(model, display_path);
  for (const GeneratedFile& f : EmitCpp(model, options)) sink.Write(f.name, f.contents);
  sink.Write(model.spec->name + ".tex", EmitLatex(model, options));
}

std::string LatexDocument(const DerivedModel& model, const std::string& display_path) {
  return EmitLatex(model, Options(model, display_path));
}

// Above this many nodes printed as a tree the summary describes the determinant instead.
constexpr double kMaxPrintedNodes = 4000;

std::string Summary(const DerivedModel& m) {
  const ModelSpec& spec = *m.spec;
  const Context& ctx = *m.ctx;
  const auto name = [&ctx](int v) { return ctx.vars()[static_cast<std::size_t>(v)].name; };
  std::ostringstream os;
  const auto count = [](int n, const std::string& what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  os << spec.name << ": " << SystemClassName(m.plan.system) << " (" << count(spec.num_wheels(), "wheel constraint")
     << " on SE(2) x " << count(spec.shape_dim(), "shape variable") << (spec.shape_dim() > 0 ? ": " : "");
  for (int j = 0; j < spec.shape_dim(); ++j) os << (j ? ", " : "") << spec.shape[static_cast<std::size_t>(j)].name;
  os << (m.plan.momentum_dim > 0 ? "; " + count(m.plan.momentum_dim, "momentum component") : "")
     << ")\n  constraint determinant: "
     << (ir::TreeSize(m.graph(), m.determinant_expr) > kMaxPrintedNodes
             ? "(a cofactor expansion on the kernel IR, too long to print)"
             : ir::TextOf(m.graph(), m.determinant_expr, name))
     << "\n"
     << "  singular configurations:";
  for (const SingularCondition& c : m.singular_set) {
    os << "\n    " << c.text;
  }
  os << "\n  quantities:";
  for (const Quantity& q : m.quantities) {
    os << "\n    " << q.name << " (" << q.rows << "x" << q.cols << (q.divides() ? ", guarded" : "") << ")";
  }
  os << "\n";
  return os.str();
}

}  // namespace locogen::gen
