#include "results/trial_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/error.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

using rg::testing::fresh_dir;
using rg::testing::slurp;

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
  r.obj_start_x_mm = 550.0 + r.dx_mm;
  r.obj_start_y_mm = r.dy_mm;
  r.obj_end_x_mm = 431.07;
  r.obj_end_y_mm = -262.5;
  r.obj_end_z_mm = 754.99;
  r.obj_end_tilt_deg = 3.25;
  r.obj_end_yaw_deg = -179.5;
  r.place_error_mm = 22.61;
  r.grasp_dx_mm = 118.25;
  r.grasp_dy_mm = -31.5;
  r.grasp_dz_mm = 0.75;
  r.first_contact_time = 1.234;
  r.ik_unreachable = cell + 1;
  r.regrasp_reasons = "beyond_tips+straddle";
  r.stop = "settled";
  r.set_down = 1;
  r.release_contacts = 3;
  r.set_down_mm = 4.5;
  r.arm_ik_held = 12;
  r.arm_swivel_jumps = 1;
  r.arm_plans_unreachable = 2;
  r.aim_assumed = 1;
  r.aim_circle_limited = 3;
  r.wire_clamps = {1, 2, 812 + cell, 0, 5};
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
  // NaN (not measured) reads back as NaN
  auto same_or_both_nan = [](double x, double y) {
    return (std::isnan(x) && std::isnan(y)) || x == y;
  };
  EXPECT_PRED2(same_or_both_nan, a.obj_start_x_mm, b.obj_start_x_mm);
  EXPECT_PRED2(same_or_both_nan, a.obj_start_y_mm, b.obj_start_y_mm);
  EXPECT_PRED2(same_or_both_nan, a.obj_end_x_mm, b.obj_end_x_mm);
  EXPECT_PRED2(same_or_both_nan, a.obj_end_y_mm, b.obj_end_y_mm);
  EXPECT_PRED2(same_or_both_nan, a.obj_end_z_mm, b.obj_end_z_mm);
  EXPECT_PRED2(same_or_both_nan, a.obj_end_tilt_deg, b.obj_end_tilt_deg);
  EXPECT_PRED2(same_or_both_nan, a.obj_end_yaw_deg, b.obj_end_yaw_deg);
  EXPECT_PRED2(same_or_both_nan, a.place_error_mm, b.place_error_mm);
  EXPECT_PRED2(same_or_both_nan, a.grasp_dx_mm, b.grasp_dx_mm);
  EXPECT_PRED2(same_or_both_nan, a.grasp_dy_mm, b.grasp_dy_mm);
  EXPECT_PRED2(same_or_both_nan, a.grasp_dz_mm, b.grasp_dz_mm);
  EXPECT_DOUBLE_EQ(a.first_contact_time, b.first_contact_time);
  EXPECT_EQ(a.ik_unreachable, b.ik_unreachable);
  EXPECT_EQ(a.regrasp_reasons, b.regrasp_reasons);
  EXPECT_EQ(a.release_contacts, b.release_contacts);
  EXPECT_PRED2(same_or_both_nan, a.set_down_mm, b.set_down_mm);
  EXPECT_EQ(a.arm_ik_held, b.arm_ik_held);
  EXPECT_EQ(a.arm_swivel_jumps, b.arm_swivel_jumps);
  EXPECT_EQ(a.arm_plans_unreachable, b.arm_plans_unreachable);
  EXPECT_EQ(a.aim_assumed, b.aim_assumed);
  EXPECT_EQ(a.aim_circle_limited, b.aim_circle_limited);
  EXPECT_EQ(a.wire_clamps, b.wire_clamps);
}

TEST(TrialCsv, OutcomeNamesRoundTrip) {
  for (int i = 0; i < 6; ++i) {
    const auto o = static_cast<TrialOutcome>(i);
    EXPECT_EQ(outcome_from_string(to_string(o)), o);
  }
  EXPECT_STREQ(to_string(TrialOutcome::kKnockedOver), "knocked_over");
  EXPECT_THROW(outcome_from_string("knocked over"), ConfigError);
}

TEST(TrialCsv, HeaderIsTheColumnTable) {
  // the documented file format: these names, in this order
  EXPECT_EQ(trial_csv_header(),
            "controller,cell,ix,iy,dx_mm,dy_mm,success,outcome,time_to_grasp_s,trial_time_s,"
            "regrasps,regrasp_kinds,peak_force_n,trigger,fault,peak_grip_force_n,"
            "command_violations,obj_start_x_mm,obj_start_y_mm,obj_end_x_mm,obj_end_y_mm,"
            "obj_end_z_mm,obj_end_tilt_deg,obj_end_yaw_deg,place_error_mm,grasp_dx_mm,grasp_dy_mm,"
            "grasp_dz_mm,first_contact_time_s,ik_unreachable,regrasp_reasons,release_contacts,"
            "set_down_mm,arm_ik_held,arm_swivel_jumps,arm_plans_unreachable,aim_assumed,"
            "aim_circle_limited,"
            "wire_clamps_arm_tau,wire_clamps_arm_gain,wire_clamps_finger_tau,"
            "wire_clamps_finger_gain,wire_clamps_pos_vel,stop,set_down");
  const std::vector<std::string> names = split_trial_row(trial_csv_header(), "header");
  const std::vector<TrialCsvColumn>& columns = trial_csv_columns();
  ASSERT_EQ(names.size(), columns.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], columns[i].name);
  EXPECT_EQ(split_trial_row(format_trial_row(awkward(2)), "row").size(), columns.size());
}

TEST(TrialCsv, EachColumnRoundTripsItsField) {
  // each column alone: its field read into an empty record writes out as it was, and changes
  // that record's field (so no column reads into another's member)
  TrialRecord full = awkward(6);
  full.success = true;  // every field off its default
  full.outcome = TrialOutcome::kSuccess;
  full.time_to_grasp = 2.5;
  full.wire_clamps[3] = 4;
  full.set_down = 1;
  int changed = 0;
  for (const TrialCsvColumn& c : trial_csv_columns()) {
    std::string field;
    c.write(field, full);
    TrialRecord back;
    std::string before;
    c.write(before, back);
    c.read(split_trial_row(field, "x").at(0), back, "x");  // as parse_trial_row: quotes undone
    std::string after;
    c.write(after, back);
    EXPECT_EQ(after, field) << c.name;
    if (before != field) {
      EXPECT_NE(before, after) << c.name;
      ++changed;
    }
    // a malformed field names its column
    if (c.name != "controller" && c.name.find("regrasp_") != 0 && c.name != "trigger" &&
        c.name != "fault" && c.name != "stop") {
      try {
        c.read("bad", back, "trials.csv:2");
        ADD_FAILURE() << c.name << " read 'bad'";
      } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("trials.csv:2: " + c.name), std::string::npos)
            << e.what();
      }
    }
  }
  EXPECT_EQ(changed, static_cast<int>(trial_csv_columns().size()));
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
  r.obj_start_x_mm = 512.5;
  r.obj_start_y_mm = 50.0;
  r.obj_end_x_mm = 448.123;
  r.obj_end_y_mm = -251.0;
  r.obj_end_z_mm = 755.0049;
  r.obj_end_tilt_deg = 1.5;
  r.obj_end_yaw_deg = -0.004;
  r.place_error_mm = 2.2;
  r.grasp_dx_mm = 120.0;
  r.grasp_dy_mm = 3.456;
  r.grasp_dz_mm = -1.0;
  r.first_contact_time = 0.95;
  r.ik_unreachable = 2;
  r.regrasp_reasons = "";
  r.release_contacts = 4;
  r.set_down_mm = 1.25;
  r.arm_ik_held = 7;
  r.arm_plans_unreachable = 1;
  r.aim_assumed = 5;
  r.aim_circle_limited = 2;
  r.wire_clamps = {0, 3, 812, 0, 1};
  r.stop = "settled";
  r.set_down = 1;
  EXPECT_EQ(format_trial_row(r),
            "baseline,7,-3,4,-37.50,50.00,1,success,1.2346,6.0000,0,,4.500,near,,12.346,3,"
            "512.50,50.00,448.12,-251.00,755.00,1.50,0.00,2.20,120.00,3.46,-1.00,0.9500,2,,4,1.25,"
            "7,0,1,5,2,0,3,812,0,1,settled,1");
  // the sentinels: never lifted, never released, never touched
  TrialRecord none;
  none.controller = "partial";
  EXPECT_EQ(format_trial_row(none),
            "partial,0,0,0,0.00,0.00,0,missed,-1.0000,0.0000,0,,0.000,,,0.000,0,"
            "0.00,0.00,0.00,0.00,0.00,0.00,0.00,0.00,,,,-1.0000,0,,-1,,0,0,0,0,0,0,0,0,0,0,,0");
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
      if (i == 2) {  // the sentinels of a trial without lift, release or contact
        r.grasp_dx_mm = r.grasp_dy_mm = r.grasp_dz_mm = kNotMeasured;
        r.first_contact_time = -1.0;
        r.release_contacts = -1;
        r.set_down_mm = kNotMeasured;
      }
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

TEST(TrialCsv, ParsedRowsFormatToTheSameBytes) {
  // what resume and merge rely on: a row read back writes out byte for byte as it was
  TrialRecord sentinel = awkward(3);
  sentinel.grasp_dx_mm = sentinel.grasp_dy_mm = sentinel.grasp_dz_mm = kNotMeasured;
  sentinel.first_contact_time = -1.0;
  sentinel.release_contacts = -1;
  sentinel.set_down_mm = kNotMeasured;
  sentinel.regrasp_reasons.clear();
  TrialRecord diverged = awkward(4);
  diverged.obj_end_x_mm = std::nan("");
  diverged.obj_end_y_mm = 1e300;      // a simulation that blew up: too wide for "%.2f"
  diverged.obj_end_yaw_deg = -0.004;  // rounds to "0.00", never "-0.00"
  for (const TrialRecord& r : {awkward(1), sentinel, diverged}) {
    const std::string row = format_trial_row(r);
    EXPECT_EQ(format_trial_row(parse_trial_row(row, "x")), row);
  }
  const TrialRecord back = parse_trial_row(format_trial_row(sentinel), "x");
  expect_same(back, sentinel);
  EXPECT_TRUE(std::isnan(back.grasp_dx_mm));
  EXPECT_TRUE(std::isnan(back.set_down_mm));
  EXPECT_EQ(back.release_contacts, -1);
  EXPECT_TRUE(std::isnan(parse_trial_row(format_trial_row(diverged), "x").obj_end_x_mm));
  EXPECT_EQ(parse_trial_row(format_trial_row(diverged), "x").obj_end_y_mm, 1e300);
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
