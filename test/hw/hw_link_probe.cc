// A program of rg_hw alone: `run --backend=can` and `hw-check` as the CAN backend's library links
// them. Nothing runs; ctest `hw_links_no_simulation` (scripts/check-links.sh) reads the shared
// libraries this program needs and fails on MuJoCo, cairo, NLopt or GL, and the link itself fails
// if hw/ calls anything of a layer above it.

#include "hw/can_run.h"
#include "hw/transport_factory.h"

int main(int argc, char** argv) {
  // the addresses keep both entry points, and all they call, in the link
  const void* volatile run = reinterpret_cast<const void*>(&rg::hw::run_on_can);
  const void* volatile buses = reinterpret_cast<const void*>(&rg::hw::open_buses);
  return (argc > 1 && argv[1][0] == '!' && run == buses) ? 1 : 0;
}
