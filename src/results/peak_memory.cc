#include "results/peak_memory.h"

#include <sys/resource.h>

namespace rg {

double peak_resident_mb() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  return usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

}  // namespace rg
