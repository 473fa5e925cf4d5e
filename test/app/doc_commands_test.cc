// The commands the docs show still exist: every `reflexgrasp SUB ...` line in a fenced code
// block of README.md, docs/*.md, hw/README.md and models/README.md names a subcommand whose
// --help lists each --option the line uses, so a renamed or removed option fails here, not on a
// reader's machine.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/file_text.h"

namespace {

namespace fs = std::filesystem;

struct DocCommand {
  std::string where;  // "docs/cli.md:12"
  std::string line;   // the command, continuation lines joined
};

// the reflexgrasp lines of every fenced block of `path`
std::vector<DocCommand> commands_in(const fs::path& path, const std::string& name) {
  std::istringstream in(rg::testing::slurp(path.string()));
  std::vector<DocCommand> out;
  bool fenced = false;
  std::string pending, pending_at;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.rfind("```", 0) == 0) {
      fenced = !fenced;
      continue;
    }
    if (!fenced) continue;
    if (!pending.empty()) {
      pending.pop_back();  // the '\\'
      pending += " " + line.substr(0, line.find(" #"));
    } else if (line.find("reflexgrasp ") != std::string::npos) {
      pending = line.substr(0, line.find(" #"));  // not the shell comment after it
      pending_at = name + ":" + std::to_string(n);
    }
    if (!pending.empty() && pending.back() != '\\') {
      out.push_back({pending_at, pending});
      pending.clear();
    }
  }
  return out;
}

TEST(DocCommands, EveryShownCommandsOptionsAreInItsHelp) {
  const fs::path root(RG_SOURCE_DIR);
  std::vector<std::pair<fs::path, std::string>> docs = {
      {root / "README.md", "README.md"},
      {root / "hw/README.md", "hw/README.md"},
      {root / "models/README.md", "models/README.md"}};
  for (const auto& entry : fs::directory_iterator(root / "docs")) {
    if (entry.path().extension() == ".md") {
      docs.emplace_back(entry.path(), "docs/" + entry.path().filename().string());
    }
  }
  // "reflexgrasp SUB" (after build/ or a path), then the line's --options
  const std::regex command(R"((?:^|[\s/])reflexgrasp\s+([a-z][a-z-]*)(.*))");
  const std::regex option(R"((?:^|[\s\[|(])(--[a-z][a-z0-9-]*))");
  std::map<std::string, std::string> help;  // subcommand -> its --help
  int checked = 0;
  for (const auto& [path, name] : docs) {
    for (const DocCommand& c : commands_in(path, name)) {
      std::smatch m;
      if (!std::regex_search(c.line, m, command)) continue;
      const std::string sub = m[1];
      const std::string rest = m[2];
      if (!help.count(sub)) {
        const rg::testing::CliResult r = rg::testing::run_cli(sub + " --help");
        help[sub] = r.code == 0 ? r.out : "";
      }
      ASSERT_FALSE(help[sub].empty()) << c.where << ": no subcommand '" << sub << "': " << c.line;
      for (auto it = std::sregex_iterator(rest.begin(), rest.end(), option);
           it != std::sregex_iterator(); ++it) {
        const std::string opt = (*it)[1];
        if (opt == "--help") continue;
        EXPECT_NE(help[sub].find(opt), std::string::npos)
            << c.where << ": `reflexgrasp " << sub << "` has no " << opt << ": " << c.line;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 20);  // the docs do show commands; a parser that finds none tests nothing
}

}  // namespace
