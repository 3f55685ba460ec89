// trajlab-cli explain: the list, one method as text and JSON, a bad id.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "plan/method_info.h"
#include "support/cli_run.h"

namespace trajlab {
namespace {

TEST(ExplainCli, ListsEveryMethod) {
  const CliResult r = runCli({"explain"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const MethodInfo& info : allMethods())
    EXPECT_NE(("\n" + r.out).find("\n" + std::string(info.id) + " "), std::string::npos)
        << info.id << "\n"
        << r.out;
  EXPECT_EQ(r.out.rfind("linear ", 0), 0u);
}

TEST(ExplainCli, OneMethodAsText) {
  const CliResult r = runCli({"explain", "linear+cubic"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* heading :
       {"Segments:", "Continuity:", "Look-ahead: 2 knots", "Equations:", "misprints", "Table 2:"})
    EXPECT_NE(r.out.find(heading), std::string::npos) << heading;
  // Equations are indented, every line of them, and aligned at '=' (f(u) above); formulas are
  // plain Unicode, no markup.
  EXPECT_NE(r.out.find("\n      f(u) = C₀ + C₁u + C₂u² + C₃u³\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n        C₀ = Θₘ₋₁,    C₁ = T·vₘ₋₁\n"), std::string::npos) << r.out;
  for (const char* markup : {"$", "\\", "_{", "^{", "`"})
    EXPECT_EQ(r.out.find(markup), std::string::npos) << markup;
}

TEST(ExplainCli, OneMethodAsJson) {
  const CliResult r = runCli({"explain", "lspb", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"id", "name", "summary", "segments", "boundary_conditions", "continuity", "lookahead_knots",
        "lookahead_why", "equations", "misprints", "paper_finding"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["id"], "lspb");
  EXPECT_EQ(j["lookahead_knots"], 1);
  EXPECT_FALSE(j["misprints"].empty());
  EXPECT_TRUE(j["equations"][0].contains("text"));
}

TEST(ExplainCli, UnknownIdIsBadInput) {
  const CliResult r = runCli({"explain", "nope"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind("unknown planner method 'nope' (known: linear, ", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace trajlab
