#pragma once
// The success-probability map: one panel per controller laid out as the grid figure (world +x up
// the page, +y to the left, finger bases in red), each cell shaded from white (p = 0) to green
// (p = 1) with its p printed, the expected area and its interval in the title. Written as
// DIR/prob.png and DIR/prob.svg.

#include <string>

#include "study/probability_study.h"

namespace rg {

void write_probability_figure(const ProbabilityReport& report, const Scenario& scenario,
                              const std::string& dir);

}  // namespace rg
