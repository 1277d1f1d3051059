// The LaTeX document (emit/latex_emitter.h): every quantity printed, and every printed formula
// equal to its kernel. Each item's twin (GiNaC syntax printed from the same form as its TeX) is
// parsed back and evaluated in 30-digit arithmetic, relations from the values of what they name,
// and compared with the kernel's IR at random configurations. Also the printer's pieces: forms,
// line breaking, readable closed forms, `locogen latex` (LatexOfQuantity).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include "../../generator/src/emit/latex/form.h"
#include "latex_relation_twins.h"
#include "locogen/catalogue/catalogue.h"
#include "locogen/emit/latex_emitter.h"
#include "locogen/eval/evaluator.h"
#include "locogen/driver/pipeline.h"

namespace locogen::gen {
namespace {

constexpr int kDigits = 30;

std::string Spec(const std::string& name) {
  if (name == "chain6") return std::string(LOCOGEN_SOURCE_DIR) + "/tests/generator/latex_chain6.yaml";
  return std::string(LOCOGEN_SOURCE_DIR) + "/models/" + name + ".yaml";
}

// The printed values of a document's items: twins parsed once, evaluated at any variables.
class Printed {
 public:
  Printed(const DerivedModel& m, const LatexFormulas& f, std::size_t num_vars) {
    for (std::size_t v = 0; v < num_vars; ++v) {
      vars_.push_back(GiNaC::symbol("v" + std::to_string(v)));
      table_["v" + std::to_string(v)] = vars_.back();
    }
    for (const LatexItem& item : f.items) {
      items_[item.key] = &item;
      if (item.relation) twins_[item.key] = Twin(m, item.key);
    }
    for (const LatexItem& item : f.items) {
      Parsed& p = parsed_[item.key];
      for (const auto& [name, twin] : item.definitions) {
        const GiNaC::symbol t(name);
        table_[name] = t;
        p.temps.push_back({t, Parse(twin)});
      }
      for (const std::string& twin : item.entry_twins) p.entries.push_back(Parse(twin));
    }
  }

  bool Has(const std::string& key) const { return items_.count(key) != 0; }

  std::vector<long double> Value(const std::string& key, const std::vector<long double>& vars) {
    const auto memo_key = std::make_pair(key, vars);
    if (auto it = memo_.find(memo_key); it != memo_.end()) return it->second;
    const LatexItem* item = items_.at(key);
    std::vector<long double> out;
    if (item->relation) {
      const RelationTwin& twin = twins_.at(key);
      if (!twin) {
        ADD_FAILURE() << key << " is printed as a relation that has no numeric twin (latex_relation_twins.cpp)";
        return std::vector<long double>(static_cast<std::size_t>(item->rows * item->cols), NAN);
      }
      out = twin([this](const std::string& k, const std::vector<long double>& x) { return Value(k, x); }, vars);
    } else {
      const Parsed& p = parsed_.at(key);
      GiNaC::exmap at;
      for (std::size_t v = 0; v < vars_.size(); ++v) at[vars_[v]] = Exact(vars[v]);
      const long saved = GiNaC::Digits;
      GiNaC::Digits = kDigits;
      for (const auto& [t, e] : p.temps) at[t] = e.subs(at).evalf();
      for (const GiNaC::ex& e : p.entries) {
        const GiNaC::ex x = e.subs(at).evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(x)) {
          ADD_FAILURE() << key << " does not evaluate to a number: " << x;
          out.push_back(NAN);
          continue;
        }
        // To long double: the double nearest, plus the double nearest the rest.
        const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(x);
        const double hi = n.to_double();
        out.push_back(static_cast<long double>(hi) + static_cast<long double>((n - Exact(hi)).to_double()));
      }
      GiNaC::Digits = saved;
    }
    memo_[memo_key] = out;
    return out;
  }

  // The exact rational value of a long double.
  static GiNaC::numeric Exact(long double x) {
    if (x == 0) return 0;
    int e = 0;
    const long double m = std::frexp(x, &e);
    const long long mi = static_cast<long long>(std::ldexp(m, 63));
    return GiNaC::numeric(mi) * GiNaC::pow(GiNaC::numeric(2), GiNaC::numeric(e - 63));
  }

 private:
  struct Parsed {
    std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> temps;
    std::vector<GiNaC::ex> entries;
  };
  GiNaC::ex Parse(const std::string& twin) {
    GiNaC::parser reader(table_, /*strict=*/true);
    return reader(twin);
  }

  std::vector<GiNaC::symbol> vars_;
  GiNaC::symtab table_;
  std::map<std::string, const LatexItem*> items_;
  std::map<std::string, RelationTwin> twins_;
  std::map<std::string, Parsed> parsed_;
  std::map<std::pair<std::string, std::vector<long double>>, std::vector<long double>> memo_;
};

// A model and its document, derived once per test program.
struct Derived {
  DerivedModel model;
  LatexFormulas formulas;
};
const Derived& Get(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Derived>> cache;
  std::unique_ptr<Derived>& d = cache[name];
  if (!d) {
    d = std::make_unique<Derived>();
    d->model = DeriveSpecFile(Spec(name));
    d->formulas = PrintLatex(d->model, {});
  }
  return *d;
}

class LatexModelTest : public ::testing::TestWithParam<std::string> {};

// Every quantity of the model is printed, none withheld.
TEST_P(LatexModelTest, PrintsEveryQuantity) {
  const DerivedModel& m = Get(GetParam()).model;
  const LatexFormulas& f = Get(GetParam()).formulas;
  EXPECT_EQ(f.document.find("too large"), std::string::npos);
  std::map<std::string, const LatexItem*> items;
  for (const LatexItem& item : f.items) items[item.key] = &item;
  for (const Quantity& q : m.quantities) {
    ASSERT_TRUE(items.count(q.name)) << q.name << " is not printed";
    const LatexItem& item = *items[q.name];
    EXPECT_FALSE(item.form.empty()) << q.name;
    EXPECT_NE(f.document.find("\\paragraph{\\texttt{" + q.name + "}}"), std::string::npos) << q.name;
    EXPECT_NE(f.document.find(item.tex), std::string::npos) << q.name << ": its block is not in the document";
    EXPECT_TRUE(item.relation || item.entry_twins.size() == static_cast<std::size_t>(q.rows * q.cols)) << q.name;
  }
}

// Every printed formula equals its kernel at 100 random configurations (normwise relative 1e-12),
// away from the singular set.
TEST_P(LatexModelTest, EveryFormulaEqualsItsKernel) {
  const DerivedModel& m = Get(GetParam()).model;
  const LatexFormulas& f = Get(GetParam()).formulas;
  const Context& ctx = *m.ctx;
  Printed printed(m, f, ctx.vars().size());
  std::mt19937_64 rng(20240614);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), unit(-1, 1);
  const Quantity* normalized = m.Find("normalized-determinant");
  int checked = 0;
  for (int trial = 0; checked < 100 && trial < 1000; ++trial) {
    std::vector<double> vars(ctx.vars().size());
    for (std::size_t v = 0; v < vars.size(); ++v) {
      const VarInfo& info = ctx.vars()[v];
      switch (info.kind) {
        case VarKind::kShape:
        case VarKind::kTheta: vars[v] = angle(rng); break;
        case VarKind::kParam:
          vars[v] = m.spec->parameters[static_cast<std::size_t>(info.index)].default_value * (1 + 0.2 * unit(rng));
          break;
        default: vars[v] = unit(rng);
      }
    }
    if (normalized && EvaluateIR(m.graph(), normalized->entries, vars)[0] < 0.1) continue;
    ++checked;
    const std::vector<long double> x(vars.begin(), vars.end());
    for (const LatexItem& item : f.items) {
      if (item.kernel.empty()) continue;
      const Quantity& q = *m.Find(item.kernel);
      std::vector<double> kernel;
      if (q.has_kernel()) {
        for (const GiNaC::numeric& v : EvaluateIRExact(m.graph(), q.entries, vars, kDigits))
          kernel.push_back(v.to_double());
      } else {
        runtime::EvalInputs in;  // derived quantities: from their source kernel, as the CLI does
        for (std::size_t v = 0; v < vars.size(); ++v) {
          const VarInfo& info = ctx.vars()[v];
          if (info.kind == VarKind::kShape) in.shape.push_back(vars[v]);
          if (info.kind == VarKind::kParam) in.params.push_back(vars[v]);
          if (info.kind == VarKind::kTheta) in.theta = vars[v];
        }
        kernel = EvaluateQuantity(m, q, in, kDigits).values;
      }
      const std::vector<long double> value = printed.Value(item.key, x);
      ASSERT_EQ(value.size(), kernel.size()) << item.key;
      // Values that vanish identically come out as rounding noise of the 30-digit evaluations.
      long double scale = 1e-12L, err = 0;
      for (std::size_t i = 0; i < kernel.size(); ++i) {
        scale = std::max(scale, std::abs(static_cast<long double>(kernel[i])));
        err = std::max(err, std::abs(value[i] - static_cast<long double>(kernel[i])));
      }
      EXPECT_LE(err, 1e-12L * scale) << item.key << " (" << item.form << ") at trial " << trial;
    }
  }
  EXPECT_EQ(checked, 100);
}

// `locogen latex` prints a formula that compiles for every quantity of the model, and for its
// last entry (amsmath, as in the document).
TEST_P(LatexModelTest, EveryQuantityAloneCompiles) {
  const DerivedModel& m = Get(GetParam()).model;
  std::string doc =
      "\\documentclass[10pt,a4paper]{article}\n\\usepackage[margin=1.5cm]{geometry}\n"
      "\\usepackage{amsmath,amssymb}\n\\allowdisplaybreaks\n\\begin{document}\n";
  for (const LatexItem& item : Get(GetParam()).formulas.items) doc += item.standalone + "\n";
  // What `locogen latex` prints is the item's; and the last entry of the last quantity
  // (LatexOfQuantity prints the whole document first: two samples).
  const Quantity& q = m.quantities.back();
  for (const LatexItem& item : Get(GetParam()).formulas.items) {
    if (item.key == q.name) {
      EXPECT_EQ(LatexOfQuantity(m, q.name), item.standalone) << q.name;
    }
  }
  doc += LatexOfQuantity(m, q.name, q.rows, q.cols) + "\n";
  doc += "\\end{document}\n";
  if (std::string(LOCOGEN_PDFLATEX).empty()) GTEST_SKIP() << "pdflatex not found";
  const std::string dir = std::string(LOCOGEN_TEST_WORK) + "/" + GetParam();
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/quantities.tex") << doc;
  const std::string cmd = "cd '" + dir + "' && '" + LOCOGEN_PDFLATEX +
                          "' -interaction=nonstopmode -halt-on-error quantities.tex > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "pdflatex failed on " << dir << "/quantities.tex";
}

INSTANTIATE_TEST_SUITE_P(Models, LatexModelTest,
                         ::testing::Values("three_link_snake", "three_link_snake_paper", "offset_wheel_snake",
                                           "five_link_snake", "two_wheel_snake", "roller_racer", "snakeboard",
                                           "chaplygin_sleigh", "floating_snake", "chain6"));

// ---- the paper's snake -----------------------------------------------------------------------

class PaperSnake : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new DerivedModel(DeriveSpecFile(Spec("three_link_snake")));
    formulas_ = new LatexFormulas(PrintLatex(*model_, {}));
  }
  static void TearDownTestSuite() {
    delete formulas_;
    delete model_;
  }
  static const LatexItem& Item(const std::string& key) {
    for (const LatexItem& i : formulas_->items) {
      if (i.key == key) return i;
    }
    throw std::out_of_range(key);
  }
  static DerivedModel* model_;
  static LatexFormulas* formulas_;
};
DerivedModel* PaperSnake::model_ = nullptr;
LatexFormulas* PaperSnake::formulas_ = nullptr;

// K as the 3 x 2 matrix (1/det) [...] of the paper's eq. (8), times -L/2.
TEST_F(PaperSnake, BodyVelocityMatrixIsOneMatrixOverTheDeterminant) {
  const LatexItem& k = Item("body-velocity-matrix");
  EXPECT_EQ(k.form, "Closed form over a common denominator.");
  EXPECT_NE(
      k.tex.find(
          "\\[ K = \\frac{1}{\\det\\omega_g} \\begin{bmatrix} -\\frac{L^{2}}{4} \\left(1 + \\cos \\alpha_{2}\\right) & "
          "-\\frac{L^{2}}{4} \\left(1 + \\cos \\alpha_{1}\\right) \\\\ 0 & 0 \\\\ -\\frac{L}{2} \\sin \\alpha_{2} & "
          "-\\frac{L}{2} \\sin \\alpha_{1} \\end{bmatrix} \\]"),
      std::string::npos)
      << k.tex;
  EXPECT_NE(
      k.tex.find("where $\\det\\omega_g = -2 L \\sin\\frac{\\alpha_{1} - \\alpha_{2}}{2} \\cos\\frac{\\alpha_{1}}{2} "
                 "\\cos\\frac{\\alpha_{2}}{2}$"),
      std::string::npos)
      << k.tex;
}

// The determinant factored as the kernel has it, and in full angles: the paper's -L/2 D.
TEST_F(PaperSnake, DeterminantInFullAnglesIsThePapersD) {
  EXPECT_EQ(Item("latex:determinant-full-angle").entry_tex[0],
            "-\\frac{L}{2} \\left(\\sin \\alpha_{1} - \\sin \\alpha_{2} + \\sin\\left(\\alpha_{1} - "
            "\\alpha_{2}\\right)\\right)");
}

// C through its Christoffel symbols, each printed in closed form over det(omega_g)^3.
TEST_F(PaperSnake, CoriolisThroughChristoffelSymbols) {
  const LatexItem& c = Item("coriolis");
  EXPECT_TRUE(c.relation);
  EXPECT_NE(c.tex.find("C_k = \\sum_{i,j} \\Gamma_{kij}"), std::string::npos);
  const LatexItem& g = Item("latex:christoffel");
  EXPECT_EQ(g.form, "Closed form over a common denominator.");
  EXPECT_EQ(g.entry_twins.size(), 8u);
  EXPECT_NE(g.tex.find("\\Gamma_{111} &= "), std::string::npos);
  EXPECT_NE(g.tex.find("(\\det\\omega_g)^{3}"), std::string::npos);
}

// The mass matrix over det(omega_g)^2, numerators collected by parameter.
TEST_F(PaperSnake, MassMatrixOverTheSquaredDeterminant) {
  const LatexItem& mt = Item("mass-matrix");
  EXPECT_EQ(mt.form, "Closed form over a common denominator.");
  EXPECT_NE(mt.entry_tex[0].find("\\frac{L^{2}}{32 (\\det\\omega_g)^{2}}"), std::string::npos) << mt.entry_tex[0];
  EXPECT_EQ(mt.entry_tex[0].find("\\sin\\frac"), std::string::npos) << "half angles left: " << mt.entry_tex[0];
}

TEST_F(PaperSnake, AppendixPrintsThePapersEquationsWithVerdicts) {
  const std::string& d = formulas_->document;
  const std::size_t appendix = d.find("\\section{The paper side by side}");
  ASSERT_NE(appendix, std::string::npos);
  for (const char* eq : {"Eqs. (6) and (8)", "Eq. (12)", "Eq. (14)", "Eqs. (19) and (20)", "Eq. (21)", "Eq. (23)",
                         "Eqs. (25) and (26)", "Eqs. (27) and (28)"}) {
    EXPECT_NE(d.find(std::string("\\paragraph{") + eq, appendix), std::string::npos) << eq;
  }
  EXPECT_NE(d.find("misprinted", appendix), std::string::npos);
  EXPECT_NE(d.find("PaperDynamicsTest.\\allowbreak{}Equation21IsNotTheMassMatrix", appendix), std::string::npos);
}

// ---- one formula at a time -------------------------------------------------------------------

TEST(LatexOfQuantityTest, QuantityEntryAndErrors) {
  const DerivedModel& m = Get("three_link_snake").model;
  const std::string k = LatexOfQuantity(m, "body-velocity-matrix");
  EXPECT_EQ(
      k.rfind("% body-velocity-matrix (Closed form over a common denominator.)\n\\[ K = \\frac{1}{\\det\\omega_g} "
              "\\begin{bmatrix}",
              0),
      0u)
      << k;
  EXPECT_EQ(LatexOfQuantity(m, "body-velocity-matrix", 3, 2),
            "% body-velocity-matrix, entry 3,2 (Closed form over a common denominator.)\n\\begin{align*}\n"
            "  K_{32} &= -\\frac{L \\sin \\alpha_{1}}{2 \\det\\omega_g}\n\\end{align*}\n");
  // A quantity printed through intermediates brings them along.
  EXPECT_NE(LatexOfQuantity(m, "coriolis").find("\\Gamma_{111}"), std::string::npos);
  EXPECT_THROW(LatexOfQuantity(m, "curl"), std::out_of_range);
  EXPECT_THROW(LatexOfQuantity(m, "body-velocity-matrix", 4, 1), std::out_of_range);
  EXPECT_THROW(LatexOfQuantity(m, "body-velocity-matrix", 1, 0), std::out_of_range);
}

// ---- forms and line breaking -------------------------------------------------------------------

using latex::Atom;
using latex::Break;
using latex::Call;
using latex::Fraction;
using latex::Neg;
using latex::Number;
using latex::Power;
using latex::Product;
using latex::Sum;
using latex::Tex;
using latex::Twin;

TEST(LatexFormTest, RendersEveryKindInTexAndTwin) {
  const auto a = Atom("\\alpha_{1}", "v1"), l = Atom("L", "v3");
  const auto half = Call("\\sin", "sin", Fraction(a, Number(2)));
  EXPECT_EQ(Tex(Product({Number(GiNaC::numeric(-1, 4)), Power(l, 2), Sum({Number(1), Call("\\cos", "cos", a)})})),
            "-\\frac{L^{2}}{4} \\left(1 + \\cos \\alpha_{1}\\right)");
  EXPECT_EQ(Twin(Product({Number(GiNaC::numeric(-1, 4)), Power(l, 2), Sum({Number(1), Call("\\cos", "cos", a)})})),
            "(-((1/4)*(v3^(2))*(1+cos(v1))))");
  EXPECT_EQ(Tex(Power(half, 3)), "\\sin^{3}\\frac{\\alpha_{1}}{2}");
  EXPECT_EQ(Tex(Fraction(l, Product({Number(4), half}))), "\\frac{L}{4 \\sin\\frac{\\alpha_{1}}{2}}");
  EXPECT_EQ(Tex(Product({Number(GiNaC::numeric(1, 8)), l, Fraction(Number(1), half), Sum({a, Neg(l)})})),
            "\\frac{L}{8 \\sin\\frac{\\alpha_{1}}{2}} \\left(\\alpha_{1} - L\\right)");
  EXPECT_EQ(Tex(Call("\\cos", "cos", Sum({a, Neg(Product({Number(2), l}))}))), "\\cos\\left(\\alpha_{1} - 2 L\\right)");
  EXPECT_EQ(Tex(Call("\\cos", "cos", Product({Number(2), a}))), "\\cos 2 \\alpha_{1}");
  EXPECT_EQ(Tex(Power(Atom("\\det\\omega_g", "d"), 2)), "\\left(\\det\\omega_g\\right)^{2}");
  EXPECT_EQ(Tex(Call("|", "abs", a)), "\\left|\\alpha_{1}\\right|");
  EXPECT_EQ(Tex(Power(Sum({a, l}), GiNaC::numeric(1, 2))), "\\sqrt{\\alpha_{1} + L}");
}

// Denominators in full angles where their half-angle degree is even (issue 23): the snakeboard's
// Delta_K is its textbook m l^2 cos^2 phi + (J + Jr + 2 Jw) sin^2 phi, not a quartic in phi / 2, and
// 1 - cos 2 phi prints as 2 sin^2 phi (the numbers are checked against the kernels by
// EveryFormulaEqualsItsKernel).
TEST(LatexSnakeboard, DenominatorsInFullAngles) {
  const LatexFormulas& f = Get("snakeboard").formulas;
  const std::string k =
      "K = \\frac{1}{-\\left(l^{2} m \\cos^{2} \\phi + \\left(J + \\mathrm{Jr} + 2 \\mathrm{Jw}\\right) "
      "\\sin^{2} \\phi\\right)}";
  EXPECT_NE(f.document.find(k), std::string::npos);
  EXPECT_NE(f.document.find("0 & \\mathrm{Jr} \\sin^{2} \\phi"), std::string::npos);
  EXPECT_NE(f.document.find("\\det\\omega_g &= 4 \\left(l^{2} \\cos^{2} \\phi + \\sin^{2} \\phi\\right)"),
            std::string::npos);
}

// A long sum breaks before its signs, inside a product's parentheses (\Bigl( \Bigr)), and a long
// denominator inside (...)^{-1}; every piece fits, and the pieces put together are the formula.
TEST(LatexFormTest, BreaksLongSums) {
  std::vector<latex::FormPtr> terms;
  for (int i = 1; i <= 40; ++i) {
    terms.push_back(Product({Number(i), Power(Atom("x_{" + std::to_string(i) + "}", "x"), 2)}));
  }
  const auto sum = Sum(terms);
  const std::vector<std::string> lines = Break(Product({Number(3), Atom("L", "L"), sum}), 300);
  ASSERT_GT(lines.size(), 3u);
  EXPECT_EQ(lines.front().rfind("3 L \\Bigl(x_{1}^{2}", 0), 0u) << lines.front();
  EXPECT_EQ(lines.back().substr(lines.back().size() - 6), "\\Bigr)");
  for (const std::string& l : lines) EXPECT_LE(latex::TexWidth(l), 300) << l;
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(lines[i].rfind("+ ", 0), 0u) << lines[i];
  const std::vector<std::string> den = Break(Fraction(Number(1), sum), 300);
  EXPECT_EQ(den.front().rfind("\\Bigl(x_{1}^{2}", 0), 0u) << den.front();
  EXPECT_EQ(den.back().substr(den.back().size() - 11), "\\Bigr)^{-1}");
}

// The width estimate against pdflatex's widths of formulas from the documents (measured once:
// actual / estimate between 0.84 and 1.09 over 272 lines; the display width leaves room for that).
TEST(LatexFormTest, WidthEstimate) {
  EXPECT_NEAR(latex::TexWidth("m_{1} + m_{2} + m_{3}"), 64.2, 5);
  EXPECT_NEAR(
      latex::TexWidth("L \\left(m_{1} \\cos^{2}\\frac{\\alpha_{1}}{2} - m_{3} \\cos^{2}\\frac{\\alpha_{2}}{2}\\right)"),
      128.2, 12);
}

}  // namespace
}  // namespace locogen::gen
