#include "experiment/trial_csv.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include "core/error.h"

namespace rg {

namespace {

constexpr const char* kOutcomeNames[] = {"success", "missed",  "knocked_over",
                                         "dropped", "timeout", "sim_fault"};
constexpr int kColumns = 17;
constexpr const char* kFix =
    "fix: delete this line (the trial reruns on resume) or use a fresh --out directory";

// to_chars is locale-independent, unlike printf's %f.
void append_fixed(std::string& out, double v, int precision) {
  if (v == 0.0) v = 0.0;  // no "-0.0" for a value that rounds to zero exactly
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, precision);
  out.append(buf, res.ptr);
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
  static const std::string header =
      "controller,cell,ix,iy,dx_mm,dy_mm,success,outcome,time_to_grasp_s,trial_time_s,regrasps,"
      "regrasp_kinds,peak_force_n,trigger,fault,peak_grip_force_n,command_violations";
  return header;
}

std::string format_trial_row(const TrialRecord& r) {
  std::string out;
  out.reserve(160);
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
  return out;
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
