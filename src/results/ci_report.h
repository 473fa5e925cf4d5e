#pragma once
// A grid study's results in the forms CI systems read: a JUnit XML report (grid --junit; one test
// case per verdict check, or one per controller when no reference was given) and a Markdown
// summary (grid --summary-md; a table row per controller and the figure), e.g. for a job's
// summary page.

#include <string>

#include "results/study_summary.h"
#include "results/study_verdict.h"

namespace rg {

// `verdict` may be null (no --expect): each controller is then a passing test case carrying its
// area. `suite` names the test suite (the scenario).
std::string junit_report(const StudySummary& summary, const StudyVerdict* verdict,
                         const std::string& suite);

// `figure` is the figure's path as the Markdown should link it.
std::string markdown_summary(const StudySummary& summary, const StudyVerdict* verdict,
                             const std::string& figure);

}  // namespace rg
