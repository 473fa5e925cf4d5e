#pragma once
// What a results directory holds, told by the files each study writes at its top (and, for a
// sweep still running, by its variants' directories), so that no command writes into another
// kind's directory, and no single-file output replaces a file of any study.

#include <string>
#include <vector>

namespace rg {

enum class ResultsKind { kNone, kGrid, kClutter, kBandwidth, kProbability, kTune };

// "grid study", "clutter study", "bandwidth sweep", "prob sweep", "tune run"; "" for kNone
const char* results_kind_name(ResultsKind kind);

// The kind of `dir` (kNone when it is missing, empty or holds no study's file).
ResultsKind results_kind(const std::string& dir);

// Refuses (ConfigError naming `flag`) a `dir` holding results of a kind other than `want`.
void check_results_kind(const std::string& dir, ResultsKind want, const std::string& flag);

// The nearest directory holding results that `path` lies in (path's own parent first); "" when
// none does.
std::string enclosing_results_dir(const std::string& path);

// A single-file output (render --out, run --video, info --save-xml, run --records), before any
// work: check_output_file's rules, and refused when it is one of `inputs` (the same file by any
// name), when an existing file lies inside a results directory, or when it exists and `force` is
// false ("fix: --force", named only when the command has it: `force_flag`).
void check_single_output(const std::string& path, const std::string& flag,
                         const std::vector<std::string>& inputs, bool force,
                         const std::string& force_flag = "--force");

// A directory output that is not a study (render --frames, clutter --video): check_output_dir,
// and refused when it is a results directory or one of `inputs`.
void check_plain_output_dir(const std::string& dir, const std::string& flag,
                            const std::vector<std::string>& inputs);

}  // namespace rg
