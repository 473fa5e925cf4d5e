#include "results/trial_csv.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "core/error.h"

namespace rg {

namespace {

constexpr const char* kFix =
    "fix: delete this line (the trial reruns on resume) or use a fresh --out directory";

// to_chars is locale-independent, unlike printf's %f.
void append_fixed(std::string& out, double v, int precision) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, precision);
  // a value too large for the buffer (a diverged simulation): the shortest exact form instead
  if (res.ec != std::errc()) res = std::to_chars(buf, buf + sizeof(buf), v);
  // no "-0.00" for a value that rounds to zero: it would read back as 0 and print without the
  // sign, and merge must write the rows it reads byte for byte
  const char* begin = buf;
  if (buf[0] == '-' && std::string_view(buf + 1, res.ptr - buf - 1).find_first_not_of("0.") ==
                           std::string_view::npos) {
    ++begin;
  }
  out.append(begin, static_cast<std::size_t>(res.ptr - begin));
}

// The columns a trial may not have measured: empty for NaN (kNotMeasured) or any non-finite value.
void append_measured(std::string& out, double v, int precision) {
  if (std::isfinite(v)) append_fixed(out, v, precision);
}

void append_string(std::string& out, const std::string& s) {
  std::string clean = s;
  for (char& c : clean) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  }
  if (clean.find_first_of(",\"") == std::string::npos) {
    out += clean;
    return;
  }
  out += '"';
  for (char c : clean) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

[[noreturn]] void fail(const std::string& where, const std::string& reason) {
  throw ConfigError(where + ": " + reason + "; " + kFix);
}

std::vector<std::string> split_fields(const std::string& line, const std::string& where) {
  std::vector<std::string> fields;
  std::string cur;
  std::size_t i = 0;
  while (true) {
    cur.clear();
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (true) {
        if (i >= line.size()) fail(where, "unterminated quoted field");
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cur += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        cur += line[i++];
      }
      if (i < line.size() && line[i] != ',') fail(where, "text after a closing quote");
    } else {
      while (i < line.size() && line[i] != ',') {
        if (line[i] == '"') fail(where, "a quote inside an unquoted field");
        cur += line[i++];
      }
    }
    fields.push_back(cur);
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return fields;
}

int parse_int(const std::string& s, const char* column, const std::string& where) {
  int v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size()) {
    fail(where, std::string(column) + ": not an integer '" + printable(s) + "'");
  }
  return v;
}

// the writer prints only finite numbers (a column not measured is empty): so does a valid row
double parse_double(const std::string& s, const char* column, const std::string& where) {
  double v = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size()) {
    fail(where, std::string(column) + ": not a number '" + printable(s) + "'");
  }
  if (!std::isfinite(v)) {
    fail(where, std::string(column) + ": '" + printable(s) + "' is not a finite number");
  }
  return v;
}

double parse_measured(const std::string& s, const char* column, const std::string& where) {
  return s.empty() ? kNotMeasured : parse_double(s, column, where);
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open for reading; fix: check the --out directory");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Column makers: the member a column holds and how it is printed and parsed.
TrialCsvColumn string_column(const char* name, std::string TrialRecord::*field) {
  return {name, [field](std::string& out, const TrialRecord& r) { append_string(out, r.*field); },
          [field](const std::string& s, TrialRecord& r, const std::string&) { r.*field = s; }};
}

TrialCsvColumn int_column(const char* name, int TrialRecord::*field) {
  return {name,
          [field](std::string& out, const TrialRecord& r) { out += std::to_string(r.*field); },
          [name, field](const std::string& s, TrialRecord& r, const std::string& where) {
            r.*field = parse_int(s, name, where);
          }};
}

// always printed, "%.<precision>f"
TrialCsvColumn fixed_column(const char* name, double TrialRecord::*field, int precision) {
  return {name,
          [field, precision](std::string& out, const TrialRecord& r) {
            append_fixed(out, r.*field, precision);
          },
          [name, field](const std::string& s, TrialRecord& r, const std::string& where) {
            r.*field = parse_double(s, name, where);
          }};
}

// empty when not measured; mm and degrees alike to 0.01
TrialCsvColumn measured_column(const char* name, double TrialRecord::*field) {
  return {name,
          [field](std::string& out, const TrialRecord& r) { append_measured(out, r.*field, 2); },
          [name, field](const std::string& s, TrialRecord& r, const std::string& where) {
            r.*field = parse_measured(s, name, where);
          }};
}

TrialCsvColumn wire_clamps_column(int kind) {
  std::string name = "wire_clamps_";
  name += hw::clamp_kind_name(static_cast<hw::ClampKind>(kind));
  return {name,
          [kind](std::string& out, const TrialRecord& r) {
            out += std::to_string(r.wire_clamps[kind]);
          },
          [name, kind](const std::string& s, TrialRecord& r, const std::string& where) {
            r.wire_clamps[kind] = parse_int(s, name.c_str(), where);
          }};
}

std::vector<TrialCsvColumn> make_columns() {
  using R = TrialRecord;
  std::vector<TrialCsvColumn> c;
  c.push_back({"controller", [](std::string& out, const R& r) { append_string(out, r.controller); },
               [](const std::string& s, R& r, const std::string& where) {
                 if (s.empty()) fail(where, "controller: empty");
                 r.controller = s;
               }});
  c.push_back(int_column("cell", &R::cell));
  c.push_back(int_column("ix", &R::ix));
  c.push_back(int_column("iy", &R::iy));
  c.push_back(fixed_column("dx_mm", &R::dx_mm, 2));
  c.push_back(fixed_column("dy_mm", &R::dy_mm, 2));
  c.push_back({"success", [](std::string& out, const R& r) { out += r.success ? '1' : '0'; },
               [](const std::string& s, R& r, const std::string& where) {
                 if (s != "0" && s != "1") fail(where, "success: expected 0 or 1, got '" + s + "'");
                 r.success = s == "1";
               }});
  c.push_back({"outcome", [](std::string& out, const R& r) { out += to_string(r.outcome); },
               [](const std::string& s, R& r, const std::string& where) {
                 try {
                   r.outcome = outcome_from_string(s);
                 } catch (const ConfigError& e) {
                   fail(where, std::string("outcome: ") + e.what());
                 }
               }});
  c.push_back(fixed_column("time_to_grasp_s", &R::time_to_grasp, 4));
  c.push_back(fixed_column("trial_time_s", &R::trial_time, 4));
  c.push_back(int_column("regrasps", &R::regrasps));
  c.push_back(string_column("regrasp_kinds", &R::regrasp_kinds));
  c.push_back(fixed_column("peak_force_n", &R::peak_force, 3));
  c.push_back(string_column("trigger", &R::trigger));
  c.push_back(string_column("fault", &R::fault));
  c.push_back(fixed_column("peak_grip_force_n", &R::peak_grip_force, 3));
  c.push_back(int_column("command_violations", &R::command_violations));
  c.push_back(measured_column("obj_start_x_mm", &R::obj_start_x_mm));
  c.push_back(measured_column("obj_start_y_mm", &R::obj_start_y_mm));
  c.push_back(measured_column("obj_end_x_mm", &R::obj_end_x_mm));
  c.push_back(measured_column("obj_end_y_mm", &R::obj_end_y_mm));
  c.push_back(measured_column("obj_end_z_mm", &R::obj_end_z_mm));
  c.push_back(measured_column("obj_end_tilt_deg", &R::obj_end_tilt_deg));
  c.push_back(measured_column("obj_end_yaw_deg", &R::obj_end_yaw_deg));
  c.push_back(measured_column("place_error_mm", &R::place_error_mm));
  c.push_back(measured_column("grasp_dx_mm", &R::grasp_dx_mm));
  c.push_back(measured_column("grasp_dy_mm", &R::grasp_dy_mm));
  c.push_back(measured_column("grasp_dz_mm", &R::grasp_dz_mm));
  c.push_back(fixed_column("first_contact_time_s", &R::first_contact_time, 4));
  c.push_back(int_column("ik_unreachable", &R::ik_unreachable));
  c.push_back(string_column("regrasp_reasons", &R::regrasp_reasons));
  c.push_back(int_column("release_contacts", &R::release_contacts));
  c.push_back(measured_column("set_down_mm", &R::set_down_mm));
  c.push_back(int_column("arm_ik_held", &R::arm_ik_held));
  c.push_back(int_column("arm_swivel_jumps", &R::arm_swivel_jumps));
  c.push_back(int_column("arm_plans_unreachable", &R::arm_plans_unreachable));
  c.push_back(int_column("aim_assumed", &R::aim_assumed));
  c.push_back(int_column("aim_circle_limited", &R::aim_circle_limited));
  for (int k = 0; k < hw::kClampKinds; ++k) c.push_back(wire_clamps_column(k));
  c.push_back(string_column("stop", &R::stop));
  c.push_back(int_column("set_down", &R::set_down));
  return c;
}

}  // namespace

const std::vector<TrialCsvColumn>& trial_csv_columns() {
  static const std::vector<TrialCsvColumn> columns = make_columns();
  return columns;
}

const std::string& trial_csv_header() {
  static const std::string header = [] {
    std::string h;
    for (const TrialCsvColumn& c : trial_csv_columns()) {
      if (!h.empty()) h += ',';
      h += c.name;
    }
    return h;
  }();
  return header;
}

std::string format_trial_row(const TrialRecord& r) {
  std::string out;
  out.reserve(320);
  bool first = true;
  for (const TrialCsvColumn& c : trial_csv_columns()) {
    if (!first) out += ',';
    first = false;
    c.write(out, r);
  }
  return out;
}

std::vector<std::string> split_trial_row(const std::string& line, const std::string& where) {
  return split_fields(line, where);
}

TrialRecord parse_trial_row(const std::string& line, const std::string& where) {
  const std::vector<TrialCsvColumn>& columns = trial_csv_columns();
  const std::vector<std::string> f = split_fields(line, where);
  if (f.size() != columns.size()) {
    fail(where,
         std::to_string(f.size()) + " columns (expected " + std::to_string(columns.size()) + ")");
  }
  TrialRecord r;
  for (std::size_t i = 0; i < columns.size(); ++i) columns[i].read(f[i], r, where);
  // the one rule across columns
  if (r.success != (r.outcome == TrialOutcome::kSuccess)) {
    fail(where, std::string("success ") + (r.success ? "1" : "0") + " contradicts outcome '" +
                    to_string(r.outcome) + "'");
  }
  // a row is valid as the writer writes it, byte for byte ("1.5" for "1.50", "+0", " 1" or a
  // control character are not): what resume keeps, merge copies and the summary counts is
  // exactly what a run would have written
  std::string again;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    again.clear();
    columns[i].write(again, r);
    const std::vector<std::string> back = split_fields(again, where);
    if (back.size() != 1 || back.front() != f[i]) {
      fail(where, columns[i].name + ": '" + printable(f[i]) +
                      "' is not as reflexgrasp writes it ('" + printable(again) + "')");
    }
  }
  // and the quoting: only a field with a comma or a quote is quoted
  if (format_trial_row(r) != line) {
    fail(where, "a field quoted that reflexgrasp writes without quotes");
  }
  return r;
}

std::vector<TrialRecord> read_trials_csv(const std::string& path, TornTail* torn) {
  if (torn != nullptr) *torn = TornTail{};
  std::vector<TrialRecord> rows;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return rows;
  const std::string text = read_all(path);
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    ++line_no;
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      // a killed writer leaves at most this one partial line; resume rewrites that trial.
      if (torn != nullptr) {
        torn->present = true;
        torn->line = line_no;
        torn->keep_bytes = pos;
        torn->text = text.substr(pos);
      }
      break;
    }
    std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    const std::string where = path + ":" + std::to_string(line_no);
    // the writer ends lines with LF alone: a CRLF file was edited elsewhere
    if (!line.empty() && line.back() == '\r') {
      throw ConfigError(where +
                        ": a CRLF line ending (reflexgrasp writes LF alone; the file was edited "
                        "or converted); fix: convert it back (sed -i 's/\\r$//' " +
                        path + ") or use a fresh --out directory");
    }
    if (line_no == 1) {
      if (line != trial_csv_header()) {
        throw ConfigError(where + ": not a trials.csv header (expected '" + trial_csv_header() +
                          "'); fix: use a fresh --out directory");
      }
      continue;
    }
    if (line.empty()) fail(where, "empty line");
    rows.push_back(parse_trial_row(line, where));
  }
  return rows;
}

bool truncate_torn_tail(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  const std::string text = read_all(path);
  if (text.empty() || text.back() == '\n') return false;
  const std::size_t last_nl = text.rfind('\n');
  const std::uintmax_t keep = last_nl == std::string::npos ? 0 : last_nl + 1;
  std::filesystem::resize_file(path, keep, ec);
  if (ec) throw IoError(path + ": cannot truncate the torn last line: " + ec.message());
  return true;
}

TrialCsvWriter::TrialCsvWriter(const std::string& dir, bool fsync_each_row)
    : path_((std::filesystem::path(dir) / "trials.csv").string()), fsync_(fsync_each_row) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError(dir + ": cannot create the output directory: " + ec.message());
  bool need_header = true;
  if (std::filesystem::exists(path_, ec) && std::filesystem::file_size(path_, ec) > 0) {
    const std::string text = read_all(path_);
    const std::size_t nl = text.find('\n');
    const std::string first = text.substr(0, nl == std::string::npos ? text.size() : nl);
    if (text.back() != '\n') {
      throw ConfigError(path_ + ": last line is torn (a killed run); fix: the caller must call " +
                        "truncate_torn_tail before appending");
    }
    if (first != trial_csv_header()) {
      throw ConfigError(path_ + ":1: not a trials.csv header; fix: use a fresh --out directory");
    }
    need_header = false;
  }
  file_ = std::fopen(path_.c_str(), "ab");
  if (file_ == nullptr) {
    throw ConfigError(path_ + ": cannot open for append: " + std::strerror(errno) +
                      "; fix: check the --out directory");
  }
  if (need_header) write_line(trial_csv_header());
}

TrialCsvWriter::~TrialCsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void TrialCsvWriter::append(const TrialRecord& record) {
  const std::string line = format_trial_row(record);
  std::lock_guard<std::mutex> lock(mutex_);
  write_line(line);
}

void TrialCsvWriter::write_line(const std::string& line) {
  // one fwrite per row: a kill tears at most the last row, never interleaves two.
  const std::string buf = line + '\n';
  if (std::fwrite(buf.data(), 1, buf.size(), file_) != buf.size() || std::fflush(file_) != 0 ||
      (fsync_ && ::fsync(fileno(file_)) != 0)) {
    throw IoError(path_ + ": write failed: " + std::strerror(errno) +
                  "; fix: free space or permissions, then run again to resume");
  }
}

}  // namespace rg
