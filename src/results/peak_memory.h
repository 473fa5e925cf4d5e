#pragma once
// The process's peak memory, for speed reports and benchmarks (never in a result file).

namespace rg {

// Peak resident set size of this process so far [MB] (getrusage ru_maxrss: every thread, the
// model and all trials' data included).
double peak_resident_mb();

}  // namespace rg
