#include "results/progress_bar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <vector>

namespace rg {
namespace {

std::string captured(char* buf, std::size_t len) {
  std::string s(buf, len);
  std::free(buf);
  return s;
}

TEST(ProgressBar, LineModePrintsEveryTenPercentFromAnyThread) {
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* f = open_memstream(&buf, &len);
  {
    ProgressBar bar(400, "grid", 0, f, ProgressBar::Mode::kAuto);  // a memstream is no TTY
    EXPECT_EQ(bar.mode(), ProgressBar::Mode::kLines);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&bar] {
        for (int i = 0; i < 100; ++i) bar.advance(1, "full (3, -2)");
      });
    }
    for (auto& th : threads) th.join();
    EXPECT_EQ(bar.done(), 400u);
  }
  std::fclose(f);
  const std::string out = captured(buf, len);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 10) << out;
  EXPECT_NE(out.find("grid: 40/400 (10%)"), std::string::npos) << out;
  EXPECT_NE(out.find("grid: 400/400 (100%)"), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos);
}

TEST(ProgressBar, ResumedStudySkipsPassedDecilesAndEndsWithALine) {
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* f = open_memstream(&buf, &len);
  {
    ProgressBar bar(100, "grid", 55, f, ProgressBar::Mode::kLines);
    bar.advance(10);  // 65: the 60 % line
  }                   // finish: a last line, short of 100 %
  std::fclose(f);
  const std::string out = captured(buf, len);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 2) << out;
  EXPECT_NE(out.find("65/100"), std::string::npos) << out;
  EXPECT_NE(out.find("took"), std::string::npos) << out;
}

TEST(ProgressBar, TerminalModeRedrawsInPlace) {
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* f = open_memstream(&buf, &len);
  {
    ProgressBar bar(1000, "grid", 0, f, ProgressBar::Mode::kTerminal);
    for (int i = 0; i < 1000; ++i) bar.advance();
  }
  std::fclose(f);
  const std::string out = captured(buf, len);
  const auto redraws = std::count(out.begin(), out.end(), '\r');
  EXPECT_GE(redraws, 2);
  EXPECT_LE(redraws, 20);  // throttled: not one per trial
  EXPECT_EQ(out.back(), '\n');
  EXPECT_NE(out.find("1000/1000 100%"), std::string::npos) << out;
}

TEST(ProgressBar, SilentPrintsNothing) {
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* f = open_memstream(&buf, &len);
  {
    ProgressBar bar(10, "grid", 0, f, ProgressBar::Mode::kSilent);
    bar.advance(10);
  }
  std::fclose(f);
  EXPECT_TRUE(captured(buf, len).empty());
}

}  // namespace
}  // namespace rg
