#include "experiment/trial_csv.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "core/error.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("rg_trial_csv_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

TrialRecord awkward(int cell) {
  TrialRecord r;
  r.controller = "full";
  r.cell = cell;
  r.ix = cell % 5 - 2;
  r.iy = -(cell / 5);
  r.dx_mm = r.ix * 12.5;
  r.dy_mm = r.iy * 12.5;
  r.success = false;
  r.outcome = TrialOutcome::kSimFault;
  r.time_to_grasp = -1.0;
  r.trial_time = 3.1416;
  r.regrasps = 2;
  r.regrasp_kinds = "pull+pinch";
  r.peak_force = 12.345;
  r.trigger = "tips, \"both\"";
  r.fault = "mjWARN_BADQACC, time = 1.2, \"nan\" in qacc";
  r.peak_grip_force = 31.25;
  r.command_violations = cell;
  return r;
}

void expect_same(const TrialRecord& a, const TrialRecord& b) {
  EXPECT_EQ(a.controller, b.controller);
  EXPECT_EQ(a.cell, b.cell);
  EXPECT_EQ(a.ix, b.ix);
  EXPECT_EQ(a.iy, b.iy);
  EXPECT_DOUBLE_EQ(a.dx_mm, b.dx_mm);
  EXPECT_DOUBLE_EQ(a.dy_mm, b.dy_mm);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_DOUBLE_EQ(a.time_to_grasp, b.time_to_grasp);
  EXPECT_DOUBLE_EQ(a.trial_time, b.trial_time);
  EXPECT_EQ(a.regrasps, b.regrasps);
  EXPECT_EQ(a.regrasp_kinds, b.regrasp_kinds);
  EXPECT_DOUBLE_EQ(a.peak_force, b.peak_force);
  EXPECT_DOUBLE_EQ(a.peak_grip_force, b.peak_grip_force);
  EXPECT_EQ(a.command_violations, b.command_violations);
  EXPECT_EQ(a.trigger, b.trigger);
  EXPECT_EQ(a.fault, b.fault);
}

TEST(TrialCsv, OutcomeNamesRoundTrip) {
  for (int i = 0; i < 6; ++i) {
    const auto o = static_cast<TrialOutcome>(i);
    EXPECT_EQ(outcome_from_string(to_string(o)), o);
  }
  EXPECT_STREQ(to_string(TrialOutcome::kKnockedOver), "knocked_over");
  EXPECT_THROW(outcome_from_string("knocked over"), ConfigError);
}

TEST(TrialCsv, RowUsesFixedFormats) {
  TrialRecord r;
  r.controller = "baseline";
  r.cell = 7;
  r.ix = -3;
  r.iy = 4;
  r.dx_mm = -37.5;
  r.dy_mm = 50.0;
  r.success = true;
  r.outcome = TrialOutcome::kSuccess;
  r.time_to_grasp = 1.23456;
  r.trial_time = 6.0;
  r.peak_force = 4.5;
  r.trigger = "near";
  r.peak_grip_force = 12.34567;
  r.command_violations = 3;
  EXPECT_EQ(format_trial_row(r),
            "baseline,7,-3,4,-37.50,50.00,1,success,1.2346,6.0000,0,,4.500,near,,12.346,3");
}

TEST(TrialCsv, RoundTripsAwkwardStrings) {
  const fs::path dir = fresh_dir("roundtrip");
  std::vector<TrialRecord> written;
  {
    TrialCsvWriter w(dir.string(), /*fsync_each_row=*/true);
    for (int i = 0; i < 4; ++i) {
      TrialRecord r = awkward(i);
      if (i == 1) r.trigger = "\"";
      if (i == 2) r.fault = ",,,";
      if (i == 3) {
        r.success = true;
        r.outcome = TrialOutcome::kSuccess;
        r.fault.clear();
      }
      w.append(r);
      written.push_back(r);
    }
  }
  TornTail torn;
  const auto rows = read_trials_csv((dir / "trials.csv").string(), &torn);
  EXPECT_FALSE(torn.present);
  ASSERT_EQ(rows.size(), written.size());
  for (std::size_t i = 0; i < rows.size(); ++i) expect_same(rows[i], written[i]);
  // a reopened writer appends without a second header
  {
    TrialCsvWriter w(dir.string());
    w.append(awkward(9));
  }
  EXPECT_EQ(read_trials_csv((dir / "trials.csv").string()).size(), 5u);
  fs::remove_all(dir);
}

TEST(TrialCsv, LineBreaksInStringsBecomeSpaces) {
  TrialRecord r = awkward(0);
  r.fault = "line one\nline two\r";
  const std::string row = format_trial_row(r);
  EXPECT_EQ(row.find('\n'), std::string::npos);
  EXPECT_EQ(parse_trial_row(row, "x").fault, "line one line two ");
}

TEST(TrialCsv, TornLastLineIsDroppedAndReported) {
  const fs::path dir = fresh_dir("torn");
  {
    TrialCsvWriter w(dir.string());
    w.append(awkward(0));
    w.append(awkward(1));
  }
  const fs::path path = dir / "trials.csv";
  const std::string whole = slurp(path);
  const std::string partial = format_trial_row(awkward(2)).substr(0, 20);
  spit(path, whole + partial);

  TornTail torn;
  const auto rows = read_trials_csv(path.string(), &torn);
  EXPECT_EQ(rows.size(), 2u);
  EXPECT_TRUE(torn.present);
  EXPECT_EQ(torn.line, 4);
  EXPECT_EQ(torn.keep_bytes, whole.size());
  EXPECT_EQ(torn.text, partial);
  // a writer refuses to append after a torn line
  EXPECT_THROW(TrialCsvWriter(dir.string()), ConfigError);

  EXPECT_TRUE(truncate_torn_tail(path.string()));
  EXPECT_EQ(slurp(path), whole);
  EXPECT_FALSE(truncate_torn_tail(path.string()));
  {
    TrialCsvWriter w(dir.string());
    w.append(awkward(2));
  }
  EXPECT_EQ(read_trials_csv(path.string(), &torn).size(), 3u);
  EXPECT_FALSE(torn.present);
  fs::remove_all(dir);
}

TEST(TrialCsv, TornHeaderLeavesAnEmptyFile) {
  const fs::path dir = fresh_dir("tornheader");
  fs::create_directories(dir);
  const fs::path path = dir / "trials.csv";
  spit(path, trial_csv_header().substr(0, 10));
  TornTail torn;
  EXPECT_TRUE(read_trials_csv(path.string(), &torn).empty());
  EXPECT_TRUE(torn.present);
  EXPECT_EQ(torn.line, 1);
  EXPECT_TRUE(truncate_torn_tail(path.string()));
  {
    TrialCsvWriter w(dir.string());
    w.append(awkward(0));
  }
  EXPECT_EQ(read_trials_csv(path.string()).size(), 1u);
  fs::remove_all(dir);
}

std::string read_error(const fs::path& path) {
  try {
    read_trials_csv(path.string());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TrialCsv, CorruptMiddleLineNamesFileAndLine) {
  const fs::path dir = fresh_dir("corrupt");
  {
    TrialCsvWriter w(dir.string());
    w.append(awkward(0));
  }
  const fs::path path = dir / "trials.csv";
  const std::string head = slurp(path);
  const std::string good = format_trial_row(awkward(1)) + "\n";
  const std::string bad_rows[] = {
      "full,1,0,0\n",                                                    // too few columns
      good.substr(0, 30) + "\n",                                         // torn, then more rows
      std::string(good).replace(good.find("sim_fault"), 9, "exploded"),  // unknown outcome
      std::string(good).replace(good.find(",0,sim_fault"), 2, ",1"),     // contradicts outcome
      "\n",
  };
  for (const std::string& bad : bad_rows) {
    spit(path, head + bad + good);
    const std::string err = read_error(path);
    EXPECT_NE(err.find(path.string() + ":3:"), std::string::npos) << err;
    EXPECT_NE(err.find("fix:"), std::string::npos) << err;
  }
  spit(path, "a,b,c\n" + good);
  EXPECT_NE(read_error(path).find(":1: not a trials.csv header"), std::string::npos);
  fs::remove_all(dir);
}

TEST(TrialCsv, MissingFileHasNoRows) {
  EXPECT_TRUE(read_trials_csv((fresh_dir("missing") / "trials.csv").string()).empty());
}

TEST(TrialCsv, ConcurrentAppendsKeepRowsWhole) {
  const fs::path dir = fresh_dir("threads");
  {
    TrialCsvWriter w(dir.string());
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&w, t] {
        for (int i = 0; i < 50; ++i) w.append(awkward(t * 50 + i));
      });
    }
    for (auto& th : threads) th.join();
  }
  EXPECT_EQ(read_trials_csv((dir / "trials.csv").string()).size(), 200u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rg
