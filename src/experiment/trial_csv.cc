#include "experiment/trial_csv.h"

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

constexpr const char* kOutcomeNames[] = {"success", "missed",  "knocked_over",
                                         "dropped", "timeout", "sim_fault"};
constexpr int kBaseColumns = 37;  // then one wire_clamps_<kind> column per hw::ClampKind
constexpr int kColumns = kBaseColumns + hw::kClampKinds;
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
    fail(where, std::string(column) + ": not an integer '" + s + "'");
  }
  return v;
}

double parse_double(const std::string& s, const char* column, const std::string& where) {
  double v = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size()) {
    fail(where, std::string(column) + ": not a number '" + s + "'");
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

}  // namespace

const char* to_string(TrialOutcome outcome) {
  const int i = static_cast<int>(outcome);
  RG_CHECK(i >= 0 && i < static_cast<int>(std::size(kOutcomeNames)), "bad TrialOutcome");
  return kOutcomeNames[i];
}

TrialOutcome outcome_from_string(const std::string& name) {
  for (std::size_t i = 0; i < std::size(kOutcomeNames); ++i) {
    if (name == kOutcomeNames[i]) return static_cast<TrialOutcome>(i);
  }
  throw ConfigError("unknown trial outcome '" + name +
                    "' (expected success|missed|knocked_over|dropped|timeout|sim_fault)");
}

const std::string& trial_csv_header() {
  static const std::string header = [] {
    std::string h =
        "controller,cell,ix,iy,dx_mm,dy_mm,success,outcome,time_to_grasp_s,trial_time_s,regrasps,"
        "regrasp_kinds,peak_force_n,trigger,fault,peak_grip_force_n,command_violations,"
        "obj_start_x_mm,obj_start_y_mm,obj_end_x_mm,obj_end_y_mm,obj_end_z_mm,obj_end_tilt_deg,"
        "obj_end_yaw_deg,place_error_mm,grasp_dx_mm,grasp_dy_mm,grasp_dz_mm,first_contact_time_s,"
        "ik_unreachable,regrasp_reasons,release_contacts,set_down_mm,arm_ik_held,arm_swivel_jumps,"
        "arm_plans_unreachable,aim_assumed";
    for (int k = 0; k < hw::kClampKinds; ++k) {
      h += ",wire_clamps_";
      h += hw::clamp_kind_name(static_cast<hw::ClampKind>(k));
    }
    return h;
  }();
  return header;
}

std::string format_trial_row(const TrialRecord& r) {
  std::string out;
  out.reserve(320);
  append_string(out, r.controller);
  out += ',' + std::to_string(r.cell) + ',' + std::to_string(r.ix) + ',' + std::to_string(r.iy);
  out += ',';
  append_fixed(out, r.dx_mm, 2);
  out += ',';
  append_fixed(out, r.dy_mm, 2);
  out += r.success ? ",1," : ",0,";
  out += to_string(r.outcome);
  out += ',';
  append_fixed(out, r.time_to_grasp, 4);
  out += ',';
  append_fixed(out, r.trial_time, 4);
  out += ',' + std::to_string(r.regrasps) + ',';
  append_string(out, r.regrasp_kinds);
  out += ',';
  append_fixed(out, r.peak_force, 3);
  out += ',';
  append_string(out, r.trigger);
  out += ',';
  append_string(out, r.fault);
  out += ',';
  append_fixed(out, r.peak_grip_force, 3);
  out += ',' + std::to_string(r.command_violations);
  for (double mm : {r.obj_start_x_mm, r.obj_start_y_mm, r.obj_end_x_mm, r.obj_end_y_mm,
                    r.obj_end_z_mm, r.obj_end_tilt_deg, r.obj_end_yaw_deg, r.place_error_mm,
                    r.grasp_dx_mm, r.grasp_dy_mm, r.grasp_dz_mm}) {
    out += ',';
    append_measured(out, mm, 2);  // mm and degrees alike: 0.01
  }
  out += ',';
  append_fixed(out, r.first_contact_time, 4);
  out += ',' + std::to_string(r.ik_unreachable) + ',';
  append_string(out, r.regrasp_reasons);
  out += ',' + std::to_string(r.release_contacts) + ',';
  append_measured(out, r.set_down_mm, 2);
  out += ',' + std::to_string(r.arm_ik_held) + ',' + std::to_string(r.arm_swivel_jumps) + ',' +
         std::to_string(r.arm_plans_unreachable) + ',' + std::to_string(r.aim_assumed);
  for (int n : r.wire_clamps) out += ',' + std::to_string(n);
  return out;
}

std::vector<std::string> split_trial_row(const std::string& line, const std::string& where) {
  return split_fields(line, where);
}

TrialRecord parse_trial_row(const std::string& line, const std::string& where) {
  const std::vector<std::string> f = split_fields(line, where);
  if (static_cast<int>(f.size()) != kColumns) {
    fail(where, std::to_string(f.size()) + " columns (expected " + std::to_string(kColumns) + ")");
  }
  TrialRecord r;
  r.controller = f[0];
  if (r.controller.empty()) fail(where, "controller: empty");
  r.cell = parse_int(f[1], "cell", where);
  r.ix = parse_int(f[2], "ix", where);
  r.iy = parse_int(f[3], "iy", where);
  r.dx_mm = parse_double(f[4], "dx_mm", where);
  r.dy_mm = parse_double(f[5], "dy_mm", where);
  if (f[6] != "0" && f[6] != "1") fail(where, "success: expected 0 or 1, got '" + f[6] + "'");
  r.success = f[6] == "1";
  try {
    r.outcome = outcome_from_string(f[7]);
  } catch (const ConfigError& e) {
    fail(where, std::string("outcome: ") + e.what());
  }
  if (r.success != (r.outcome == TrialOutcome::kSuccess)) {
    fail(where, "success " + f[6] + " contradicts outcome '" + f[7] + "'");
  }
  r.time_to_grasp = parse_double(f[8], "time_to_grasp_s", where);
  r.trial_time = parse_double(f[9], "trial_time_s", where);
  r.regrasps = parse_int(f[10], "regrasps", where);
  r.regrasp_kinds = f[11];
  r.peak_force = parse_double(f[12], "peak_force_n", where);
  r.trigger = f[13];
  r.fault = f[14];
  r.peak_grip_force = parse_double(f[15], "peak_grip_force_n", where);
  r.command_violations = parse_int(f[16], "command_violations", where);
  r.obj_start_x_mm = parse_measured(f[17], "obj_start_x_mm", where);
  r.obj_start_y_mm = parse_measured(f[18], "obj_start_y_mm", where);
  r.obj_end_x_mm = parse_measured(f[19], "obj_end_x_mm", where);
  r.obj_end_y_mm = parse_measured(f[20], "obj_end_y_mm", where);
  r.obj_end_z_mm = parse_measured(f[21], "obj_end_z_mm", where);
  r.obj_end_tilt_deg = parse_measured(f[22], "obj_end_tilt_deg", where);
  r.obj_end_yaw_deg = parse_measured(f[23], "obj_end_yaw_deg", where);
  r.place_error_mm = parse_measured(f[24], "place_error_mm", where);
  r.grasp_dx_mm = parse_measured(f[25], "grasp_dx_mm", where);
  r.grasp_dy_mm = parse_measured(f[26], "grasp_dy_mm", where);
  r.grasp_dz_mm = parse_measured(f[27], "grasp_dz_mm", where);
  r.first_contact_time = parse_double(f[28], "first_contact_time_s", where);
  r.ik_unreachable = parse_int(f[29], "ik_unreachable", where);
  r.regrasp_reasons = f[30];
  r.release_contacts = parse_int(f[31], "release_contacts", where);
  r.set_down_mm = parse_measured(f[32], "set_down_mm", where);
  r.arm_ik_held = parse_int(f[33], "arm_ik_held", where);
  r.arm_swivel_jumps = parse_int(f[34], "arm_swivel_jumps", where);
  r.arm_plans_unreachable = parse_int(f[35], "arm_plans_unreachable", where);
  r.aim_assumed = parse_int(f[36], "aim_assumed", where);
  for (int k = 0; k < hw::kClampKinds; ++k) {
    const std::string column =
        std::string("wire_clamps_") + hw::clamp_kind_name(static_cast<hw::ClampKind>(k));
    r.wire_clamps[k] = parse_int(f[kBaseColumns + k], column.c_str(), where);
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
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = path + ":" + std::to_string(line_no);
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
  if (ec) throw std::runtime_error(path + ": cannot truncate the torn last line: " + ec.message());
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
    if (first != trial_csv_header() && first != trial_csv_header() + "\r") {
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
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  }
}

}  // namespace rg
