// The quantity catalogue: unique names and kernel functions, every quantity of every built-in
// model declared, the README's quantity table printed from it; the built-in models' documents.
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "locogen/catalogue/catalogue.h"
#include "locogen/catalogue/quantity.h"
#include "locogen/driver/pipeline.h"
#include "locogen/spec/spec_parser.h"
#include "locogen/models/builtin.h"

namespace locogen::gen {
namespace {

TEST(CatalogueTest, NamesAndFunctionsAreUnique) {
  std::set<std::string> names, functions;
  for (const QuantityDecl& q : Catalogue()) {
    EXPECT_TRUE(names.insert(q.name).second) << q.name;
    if (q.derived_from == nullptr) {
      EXPECT_TRUE(functions.insert(q.function).second) << q.function;
    } else {
      EXPECT_STREQ(q.function, "") << q.name << " has no kernel of its own";
      EXPECT_GE(CatalogueIndex(q.derived_from), 0) << q.name;
    }
  }
  EXPECT_EQ(CatalogueIndex("no-such-quantity"), -1);
  EXPECT_THROW(Declared("no-such-quantity"), std::logic_error);
}

// The registry of every built-in model lists its quantities in catalogue order, with the
// catalogue's descriptions (or the declared variant).
TEST(CatalogueTest, BuiltinRegistriesFollowTheCatalogue) {
  for (const runtime::ModelInfo* info : models::BuiltinModels()) {
    int last = -1;
    for (const runtime::QuantityInfo& q : info->quantities) {
      const int i = CatalogueIndex(q.name);
      ASSERT_GE(i, 0) << info->name << " " << q.name;
      EXPECT_GT(i, last) << info->name << " " << q.name;
      last = i;
      const QuantityDecl& d = Declared(q.name);
      const bool variant = d.variant_description != nullptr && std::string(q.description) == d.variant_description;
      EXPECT_TRUE(variant || std::string(q.description) == d.description) << info->name << " " << q.name;
      const bool momentum = runtime::FindQuantity(*info, "momentum-basis") != nullptr;
      EXPECT_EQ(q.inputs, d.inputs | (momentum ? d.momentum_inputs : 0u)) << info->name << " " << q.name;
    }
  }
}

// The ids are the catalogue's positions and name its rows.
TEST(CatalogueTest, IdsNameTheRows) {
  EXPECT_STREQ(NameOf(QuantityId::kLocalConnection), "local-connection");
  EXPECT_STREQ(Declared(QuantityId::kLarcSingularValues).function, "");
  EXPECT_STREQ(Declared(QuantityId::kForwardDynamics).function, "ForwardDynamics");
  for (const QuantityDecl& q : Catalogue()) EXPECT_EQ(&Declared(q.id), &Declared(q.name)) << q.name;
}

// The requirements are met or not as the system facts say, and the first unmet one is named in
// Requirement's order.
TEST(CatalogueTest, UnmetNamesTheFirstMissingRequirement) {
  const SystemFacts snake{2, 3, 0, true}, snakeboard{2, 2, 1, true}, sleigh{0, 1, 2, true}, bare{1, 3, 0, false};
  EXPECT_EQ(Unmet(Declared(QuantityId::kLarcDeterminant), snake), 0u);
  EXPECT_EQ(Unmet(Declared(QuantityId::kLarcDeterminant), snakeboard), kNeedsNoDrift);
  EXPECT_EQ(Unmet(Declared(QuantityId::kLarcDeterminant), bare), kNeedsBracketPair);
  EXPECT_EQ(Unmet(Declared(QuantityId::kHeightFunction), snakeboard), 0u);
  EXPECT_EQ(Unmet(Declared(QuantityId::kMomentumBasis), snake), kNeedsMomentum);
  EXPECT_EQ(Unmet(Declared(QuantityId::kPaperEq21MassMatrix), snakeboard), kNeedsKinematic);
  EXPECT_EQ(Unmet(Declared(QuantityId::kMassMatrix), bare), kNeedsDynamics);
  EXPECT_EQ(Unmet(Declared(QuantityId::kMassMatrix), sleigh), kNeedsShape);
  EXPECT_EQ(Unmet(Declared(QuantityId::kScaledMomentumFactor), sleigh), kNeedsExactMomentumScale);
  EXPECT_EQ(Unmet(Declared(QuantityId::kConstraintMatrix), SystemFacts{2, 0, 3, true}), kNeedsRows);
}

// A derivation's quantities are checked against the requirements: one missing or one too many
// is an internal error.
TEST(CatalogueTest, DerivationsAreCheckedAgainstTheRequirements) {
  const SystemFacts sleigh{0, 1, 2, true};
  std::vector<Quantity> quantities;
  for (const QuantityDecl& d : Catalogue()) {
    if (Unmet(d, sleigh) == 0) quantities.push_back(MakeQuantity(d.id, 1, 1, {}));
  }
  EXPECT_NO_THROW(CheckAgainstCatalogue(quantities, sleigh));
  std::vector<Quantity> missing(quantities.begin() + 1, quantities.end());
  EXPECT_THROW(CheckAgainstCatalogue(missing, sleigh), std::logic_error);
  std::vector<Quantity> extra = quantities;
  extra.push_back(MakeQuantity(QuantityId::kMassMatrix, 1, 1, {}));
  EXPECT_THROW(CheckAgainstCatalogue(extra, sleigh), std::logic_error);
}

// The documents compiled into the build (what the CLI and the report print for a built-in model)
// are the documents a derivation prints now, byte for byte; another name has none.
TEST(CatalogueTest, BuiltinDocumentsAreTheDerivedOnes) {
  for (const char* name : {"three_link_snake", "snakeboard", "chaplygin_sleigh"}) {
    const runtime::ModelInfo* info = runtime::FindModel(models::BuiltinModels(), name);
    ASSERT_NE(info, nullptr) << name;
    const std::string path = std::string("models/") + name + ".yaml";
    const std::string derived = LatexDocument(Derive(ParseSpecText(info->spec_text, path)), path);
    EXPECT_EQ(models::BuiltinDocument(name), derived) << name;
  }
  for (const runtime::ModelInfo* info : models::BuiltinModels()) {
    EXPECT_EQ(models::BuiltinDocument(info->name).rfind("% GENERATED by locogen", 0), 0u) << info->name;
  }
  EXPECT_EQ(models::BuiltinDocument("no_such_model"), "");
}

// README.md's table between the markers is CatalogueMarkdownTable(); on a mismatch this prints
// the table to paste.
TEST(CatalogueTest, ReadmeTableMatches) {
  std::ifstream in(std::string(LOCOGEN_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(in.good());
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string readme = buffer.str();
  const std::string begin = "<!-- quantity-table:begin (generated from the catalogue; CatalogueTest) -->\n";
  const std::string end = "<!-- quantity-table:end -->";
  const std::size_t b = readme.find(begin), e = readme.find(end);
  ASSERT_NE(b, std::string::npos) << "README.md lacks the marker: " << begin;
  ASSERT_NE(e, std::string::npos) << "README.md lacks the marker: " << end;
  const std::string table = readme.substr(b + begin.size(), e - b - begin.size());
  EXPECT_EQ(table, CatalogueMarkdownTable()) << "README.md's quantity table should read:\n" << CatalogueMarkdownTable();
}

}  // namespace
}  // namespace locogen::gen
