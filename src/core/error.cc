#include "core/error.h"

#include <cstdio>
#include <cstdlib>

namespace rg {

void check_failed(const char* expr, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "%s:%d: CHECK(%s) failed: %s\n", file, line, expr, msg);
  std::abort();
}

}  // namespace rg
