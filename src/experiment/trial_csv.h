#pragma once
// trials.csv (DESIGN.md §9): one row per finished trial, appended and flushed as trials finish so
// a killed study loses nothing it already wrote and can resume. Numbers are printed with fixed,
// locale-independent formats: offsets "%.2f" mm, times "%.4f" s, forces "%.3f" N. peak_grip_force_n
// is the largest force one finger (or the palm) exerted on the object; command_violations counts
// the controller ticks whose command broke a joint or torque limit (command_check.h).
//
// Columns, in order:
//   controller,cell,ix,iy,dx_mm,dy_mm,success,outcome,time_to_grasp_s,trial_time_s,regrasps,
//   regrasp_kinds,peak_force_n,trigger,fault,peak_grip_force_n,command_violations
// success is 0|1; outcome is one of success|missed|knocked_over|dropped|timeout|sim_fault.
// Strings are quoted (RFC 4180, "" for a quote) when they hold a comma or a quote; line breaks
// and other control characters in strings are written as spaces so one row is one line.

#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "experiment/trial_record.h"

namespace rg {

// The header line, without the newline.
const std::string& trial_csv_header();

// One row, without the newline.
std::string format_trial_row(const TrialRecord& record);

// Parses one row (no newline). Throws ConfigError "where: reason; fix" for a malformed row.
TrialRecord parse_trial_row(const std::string& line, const std::string& where);

// A last line without its newline: the row a killed run was writing.
struct TornTail {
  bool present = false;
  int line = 0;                   // 1-based line number of the torn text
  std::uintmax_t keep_bytes = 0;  // file size that keeps every complete line
  std::string text;               // what was dropped
};

// Reads a whole trials.csv. A missing or empty file gives no rows. A torn final line is dropped
// and reported through torn (when given); any other malformed line, or a wrong header, throws
// ConfigError naming path:line and the fix.
std::vector<TrialRecord> read_trials_csv(const std::string& path, TornTail* torn = nullptr);

// Cuts a torn final line off path so appending can resume. Returns true when it cut something.
// A missing file is left alone.
bool truncate_torn_tail(const std::string& path);

// Appends rows to DIR/trials.csv, writing the header when the file is new or empty. Each append
// is one write followed by fflush (and fsync when asked), so a row is either whole on disk or
// torn at the end, where read_trials_csv finds it. Thread-safe.
class TrialCsvWriter {
 public:
  // Creates DIR when needed. Throws ConfigError when the existing file has another header or a
  // torn last line (call truncate_torn_tail first).
  explicit TrialCsvWriter(const std::string& dir, bool fsync_each_row = false);
  ~TrialCsvWriter();
  TrialCsvWriter(const TrialCsvWriter&) = delete;
  TrialCsvWriter& operator=(const TrialCsvWriter&) = delete;

  // Throws std::runtime_error when the write fails (disk full, ...).
  void append(const TrialRecord& record);
  const std::string& path() const { return path_; }

 private:
  void write_line(const std::string& line);

  std::string path_;
  bool fsync_ = false;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

}  // namespace rg
