#include "results/ci_report.h"

#include <cstdio>
#include <sstream>

namespace rg {

namespace {

// XML attribute and text escaping (names and messages are ours, but a scenario path is not)
std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        // control characters are not allowed in XML 1.0
        out += static_cast<unsigned char>(c) < 0x20 && c != '\t' ? '?' : c;
    }
  }
  return out;
}

// Markdown table cells: a '|' would end the cell
std::string md_cell(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

}  // namespace

std::string junit_report(const StudySummary& s, const StudyVerdict* verdict,
                         const std::string& suite) {
  std::ostringstream cases;
  int tests = 0, failures = 0;
  const std::string classname = "grid." + xml_escaped(suite);
  if (verdict) {
    for (const VerdictCheck& c : verdict->checks) {
      ++tests;
      cases << "    <testcase classname=\"" << classname << "\" name=\"" << xml_escaped(c.name)
            << "\">\n";
      if (!c.ok && c.gates) {
        ++failures;
        cases << "      <failure message=\"" << xml_escaped(c.text) << "\">"
              << xml_escaped(c.text + " (tolerance " + std::to_string(verdict->tolerance_cells) +
                             " cells, reference " + verdict->reference + ")")
              << "</failure>\n";
      }
      cases << "      <system-out>" << xml_escaped(c.text) << "</system-out>\n";
      cases << "    </testcase>\n";
    }
  } else {
    for (const ControllerSummary& c : s.controllers) {
      ++tests;
      cases << "    <testcase classname=\"" << classname << "\" name=\"" << xml_escaped(c.name)
            << " area\">\n      <system-out>" << xml_escaped(c.name) << ": " << c.successes
            << " cells, " << format("%.2f", c.area_mm2) << " mm^2, bounded "
            << (c.bounded ? "yes" : "no") << "</system-out>\n    </testcase>\n";
    }
  }
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites tests=\"" << tests << "\" failures=\"" << failures << "\">\n"
      << "  <testsuite name=\"" << classname << "\" tests=\"" << tests << "\" failures=\""
      << failures << "\" errors=\"0\" skipped=\"0\">\n"
      << cases.str() << "  </testsuite>\n</testsuites>\n";
  return xml.str();
}

std::string markdown_summary(const StudySummary& s, const StudyVerdict* verdict,
                             const std::string& figure) {
  std::ostringstream md;
  md << "### Grid study: " << md_cell(s.info.scenario) << "\n\n"
     << format("%.2f", s.info.step_mm) << " mm grid, seed " << s.info.seed << "\n\n"
     << "| controller | successes | area [mm²] | paper [mm²] | bounded |";
  if (verdict) md << " vs reference |";
  md << "\n|---|---|---|---|---|" << (verdict ? "---|" : "") << "\n";
  for (const ControllerSummary& c : s.controllers) {
    const double paper = paper_area_mm2(c.name);
    md << "| " << md_cell(c.name) << " | " << c.successes << " | " << format("%.2f", c.area_mm2)
       << " | " << (paper > 0 ? format("%.0f", paper) : std::string("-")) << " | "
       << (c.bounded ? "yes" : "**no**") << " |";
    if (verdict) {
      std::string cell = "-";
      for (const VerdictCheck& v : verdict->checks) {
        if (v.name == c.name + " area") cell = v.ok ? "ok" : "**moved**";
      }
      md << " " << cell << " |";
    }
    md << "\n";
  }
  md << "\n| increase | ours | paper |\n|---|---|---|\n";
  for (const AreaIncrease& a : s.increases) {
    md << "| " << md_cell(a.num + " / " + a.den) << " | "
       << (a.valid ? format("%+.1f %%", a.pct) : std::string("-")) << " | "
       << format("%+.1f %%", a.paper_pct) << " |\n";
  }
  if (verdict) {
    md << "\nAgainst `" << md_cell(verdict->reference) << "` (tolerance "
       << verdict->tolerance_cells << " cells): "
       << (verdict->ok() ? "**pass**" : "**" + std::to_string(verdict->failures()) + " moved**")
       << "\n";
    for (const VerdictCheck& v : verdict->checks) {
      if (!v.ok) md << "- " << md_cell(v.text) << "\n";
    }
  }
  md << "\n![grid study](" << figure << ")\n";
  return md.str();
}

}  // namespace rg
