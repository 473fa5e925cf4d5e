#include "core/error.h"

#include <cstdio>
#include <cstdlib>

namespace rg {

void check_failed(const char* expr, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "%s:%d: CHECK(%s) failed: %s\n", file, line, expr, msg);
  std::abort();
}

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_chars) {
      out.append("...");  // not out + "...": GCC 12 warns falsely (-Wrestrict) on that
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

}  // namespace rg
