// The corpus of rejected specs through the whole derivation, in process: every spec of
// tests/specs/unsupported/ (the parser accepts it, the derivation rejects the system) and every
// spec of tests/specs/bad/ marked "# rejected by the derivation" must fail with the diagnostic of
// its first line ("# expect: REGEX"), as `locogen derive` prints it. (The parser-rejected specs of
// tests/specs/bad/ are SpecCorpusTest in spec_error_test.cpp; a handful of ctest badspec.* cases
// run both executables to check the exit-code wiring.)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "locogen/core/diagnostics.h"
#include "locogen/driver/pipeline.h"
#include "stage_support.h"

namespace locogen::gen {
namespace {

namespace fs = std::filesystem;
using stage_test::ExpectedDiagnostic;
using stage_test::SourcePath;

bool RejectedByTheDerivation(const fs::path& file) {
  std::ifstream in(file);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  return second.rfind("# rejected by the derivation", 0) == 0;
}

std::vector<std::string> Corpus() {
  std::vector<std::string> relative;
  for (const char* dir : {"tests/specs/unsupported", "tests/specs/bad"}) {
    for (const auto& entry : fs::directory_iterator(SourcePath(dir))) {
      if (entry.path().extension() != ".yaml") continue;
      if (std::string(dir) == "tests/specs/bad" && !RejectedByTheDerivation(entry.path())) continue;
      relative.push_back(std::string(dir) + "/" + entry.path().filename().string());
    }
  }
  std::sort(relative.begin(), relative.end());
  return relative;
}

TEST(SpecCorpusDerivationTest, EveryRejectedSystemFailsWithItsExpectedDiagnostic) {
  const std::vector<std::string> corpus = Corpus();
  EXPECT_GE(corpus.size(), 14u);
  for (const std::string& relative : corpus) {
    SCOPED_TRACE(relative);
    const std::string expect = ExpectedDiagnostic(relative);
    ASSERT_FALSE(expect.empty()) << "the first line must be '# expect: REGEX'";
    try {
      DeriveSpecFile(SourcePath(relative), {});
      ADD_FAILURE() << "derived without error";
    } catch (const SpecError& e) {
      EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(expect)))
          << "diagnostic: " << e.what() << "\nexpected:   " << expect;
    }
  }
}

}  // namespace
}  // namespace locogen::gen
