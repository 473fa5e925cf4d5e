// grid --expect's verdict and the CI reports: a study judged against a reference summary.json
// passes while every area stays within the tolerance in cells, fails (one line naming the
// controller) when one moves beyond it or a bounded set reaches the border, and refuses a
// reference of another grid; the JUnit and Markdown reports carry the same checks.

#include "results/study_verdict.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "nested_rows.h"
#include "results/ci_report.h"

namespace rg {
namespace {

StudyInfo verdict_grid() {
  StudyInfo info;
  info.scenario = "scenarios/grid_cup.yaml";
  info.seed = 3;
  info.step_mm = 25.0;
  info.ix_min = info.iy_min = -6;
  info.ix_max = info.iy_max = 6;
  info.controllers = {"baseline", "partial", "full"};
  return info;
}

// the n cells nearest the nominal one succeed for each controller (discs well inside the grid)
StudySummary verdict_study(int n_base, int n_partial, int n_full) {
  const StudyInfo info = verdict_grid();
  return summarize_study(rg::testing::nested_rows(info, n_base, n_partial, n_full), info);
}

std::string reference_of(const StudySummary& s) { return summary_to_json(s).dump(2); }

const VerdictCheck* check_named(const StudyVerdict& v, const std::string& name) {
  for (const VerdictCheck& c : v.checks) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

TEST(StudyVerdict, TheSameStudyPassesAndEveryControllerHasItsLine) {
  const StudySummary s = verdict_study(20, 25, 30);
  const StudyVerdict v = judge_study(s, reference_of(s), "ref.json", 1);
  EXPECT_TRUE(v.ok());
  for (const char* name : {"baseline area", "partial area", "full area"}) {
    const VerdictCheck* c = check_named(v, name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_TRUE(c->ok) << c->text;
  }
  EXPECT_NE(check_named(v, "baseline area")->text.find("20 cells (12500 mm^2), reference 20 cells"),
            std::string::npos);
  // the ratios are shown with the range a one-cell move of either area allows: 25/20 -> +25 %,
  // 24/21 -> +14.3 %, 26/19 -> +36.8 %
  const VerdictCheck* ratio = check_named(v, "partial / baseline");
  ASSERT_NE(ratio, nullptr);
  EXPECT_FALSE(ratio->gates);
  EXPECT_NE(ratio->text.find("+25.0 %, reference +25.0 % (+14.3 ... +36.8 %)"), std::string::npos)
      << ratio->text;
}

TEST(StudyVerdict, AMoveWithinTheToleranceIsOkBeyondItFailsNamingTheController) {
  const std::string ref = reference_of(verdict_study(20, 25, 30));
  EXPECT_TRUE(judge_study(verdict_study(21, 24, 30), ref, "ref.json", 1).ok());
  const StudyVerdict v = judge_study(verdict_study(20, 23, 30), ref, "ref.json", 1);
  EXPECT_FALSE(v.ok());
  EXPECT_EQ(v.failures(), 1);
  const VerdictCheck* c = check_named(v, "partial area");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->ok);
  EXPECT_NE(c->text.find("partial: 23 cells"), std::string::npos) << c->text;
  EXPECT_NE(c->text.find("-2 cells"), std::string::npos) << c->text;
  // a wider tolerance lets the same move pass; 0 fails any move
  EXPECT_TRUE(judge_study(verdict_study(20, 23, 30), ref, "ref.json", 2).ok());
  EXPECT_FALSE(judge_study(verdict_study(21, 25, 30), ref, "ref.json", 0).ok());
}

TEST(StudyVerdict, AControllerMissingFromTheStudyFails) {
  const std::string ref = reference_of(verdict_study(20, 25, 30));
  StudySummary s = verdict_study(20, 25, 30);
  s.controllers.erase(s.controllers.begin() + 2);  // no full
  const StudyVerdict v = judge_study(s, ref, "ref.json", 1);
  EXPECT_FALSE(v.ok());
  EXPECT_NE(check_named(v, "full area")->text.find("full: not in this study"), std::string::npos);
}

TEST(StudyVerdict, ASetThatReachesTheBorderFailsWhenTheReferenceWasBounded) {
  const std::string ref = reference_of(verdict_study(20, 25, 30));
  StudySummary s = verdict_study(20, 25, 30);
  s.controllers[0].bounded = false;
  s.controllers[0].border_successes = 2;
  const StudyVerdict v = judge_study(s, ref, "ref.json", 1);
  EXPECT_FALSE(v.ok());
  const VerdictCheck* c = check_named(v, "baseline bounded");
  ASSERT_NE(c, nullptr);
  EXPECT_NE(c->text.find("2 successes on the grid's border"), std::string::npos);
}

TEST(StudyVerdict, AReferenceOfAnotherGridOrNoSummaryIsRefusedNamingTheFile) {
  const StudySummary s = verdict_study(20, 25, 30);
  StudyInfo other = verdict_grid();
  other.step_mm = 12.5;
  StudySummary finer = s;
  finer.info = other;
  auto error_of = [&](const std::string& text) {
    try {
      judge_study(s, text, "ref.json", 1);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(reference_of(finer)).find("--expect ref.json: a 12.5 mm grid"),
            std::string::npos);
  StudySummary wider = s;
  wider.info.ix_max = 8;
  EXPECT_NE(error_of(reference_of(wider)).find("--expect ref.json: cells ix [-6,8]"),
            std::string::npos);
  EXPECT_NE(error_of("{\"seed\": 1}").find("no 'grid'"), std::string::npos);
  EXPECT_NE(error_of("not json").find("not JSON"), std::string::npos);
}

TEST(CiReport, TheJunitReportHasOneCasePerCheckAndAFailurePerMove) {
  const std::string ref = reference_of(verdict_study(20, 25, 30));
  const StudySummary s = verdict_study(20, 22, 30);
  const StudyVerdict v = judge_study(s, ref, "ref.json", 1);
  const std::string xml = junit_report(s, &v, "scen<1>.yaml");
  EXPECT_NE(xml.find("<testsuite name=\"grid.scen&lt;1&gt;.yaml\" tests=\"" +
                     std::to_string(v.checks.size()) + "\" failures=\"1\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("name=\"partial area\">\n      <failure message=\"partial: 22 cells"),
            std::string::npos)
      << xml;
  // the ratios are information, never a failure of their own
  EXPECT_EQ(xml.find("name=\"partial / baseline\">\n      <failure"), std::string::npos);
  // without a reference: one passing case per controller
  const std::string plain = junit_report(s, nullptr, "s.yaml");
  EXPECT_NE(plain.find("tests=\"3\" failures=\"0\""), std::string::npos) << plain;
}

TEST(CiReport, TheMarkdownSummaryHasARowPerControllerTheVerdictAndTheFigure) {
  const std::string ref = reference_of(verdict_study(20, 25, 30));
  const StudySummary s = verdict_study(20, 22, 30);
  const StudyVerdict v = judge_study(s, ref, "ref.json", 1);
  const std::string md = markdown_summary(s, &v, "out/grid.png");
  EXPECT_NE(md.find("| baseline | 20 | 12500.00 | 11250 | yes | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("| partial | 22 | 13750.00 | 14530 | yes | **moved** |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("(tolerance 1 cells): **1 moved**"), std::string::npos) << md;
  EXPECT_NE(md.find("![grid study](out/grid.png)"), std::string::npos) << md;
}

}  // namespace
}  // namespace rg
