#pragma once
// trials.csv (docs/design.md): a row per finished trial, appended and flushed as trials finish so
// a killed study loses nothing it already wrote and can resume. Numbers are printed with fixed,
// locale-independent formats: offsets and positions "%.2f" mm, angles "%.2f" deg, times "%.4f" s,
// forces "%.3f" N. peak_grip_force_n is the largest force one finger (or the palm) exerted on the
// object; command_violations counts the controller ticks whose command broke a joint or torque
// limit (command_check.h). The object columns are simulation ground truth (trial_record.h).
//
// Columns, in order: trial_csv_columns() below (the header line names them).
// wire_clamps_* count the command fields sim.wire_codecs saturated at the wire's range ends, per
// field and controller tick (src/wire/wire_clamps.h); 0 with the codecs off.
// success is 0|1; outcome is one of success|missed|knocked_over|dropped|timeout|sim_fault.
// Sentinels: time_to_grasp_s and first_contact_time_s are -1 when it never happened,
// release_contacts is -1 when the controller never released; the mm/deg columns from obj_start_x_mm
// on, and set_down_mm, are empty when not measured (grasp_d*_mm without a lift, set_down_mm
// without a release) or not finite, and read back as NaN.
// Strings are quoted (RFC 4180, "" for a quote) when they hold a comma or a quote; line breaks
// and other control characters in strings are written as spaces so one row is one line.

#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "trial/trial_record.h"

namespace rg {

// One column of trials.csv: its name in the header, how a record's field is appended to a row
// and how a field is read back into a record (throwing ConfigError "where: name: reason; fix").
struct TrialCsvColumn {
  std::string name;
  std::function<void(std::string& row, const TrialRecord& record)> write;
  std::function<void(const std::string& field, TrialRecord& record, const std::string& where)> read;
};

// The columns in file order: the header, format_trial_row and parse_trial_row all derive from
// this one table.
const std::vector<TrialCsvColumn>& trial_csv_columns();

// The header line, without the newline.
const std::string& trial_csv_header();

// One row, without the newline.
std::string format_trial_row(const TrialRecord& record);

// Parses one row (no newline). Throws ConfigError "where: reason; fix" for a malformed row.
TrialRecord parse_trial_row(const std::string& line, const std::string& where);

// Splits one row into its fields (quotes undone), without checking them. Throws ConfigError for
// a malformed quote.
std::vector<std::string> split_trial_row(const std::string& line, const std::string& where);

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
