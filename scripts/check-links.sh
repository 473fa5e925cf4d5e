#!/usr/bin/env bash
# The shared libraries a program needs (its link line, as readelf -d lists them) against the
# layers it may use: `check-links.sh PROGRAM` fails, one line per library, when PROGRAM needs
# MuJoCo, cairo, NLopt or GL. Run by ctest `hw_links_no_simulation` on test/hw/hw_link_probe.cc,
# a program of rg_hw alone (linked with --no-as-needed, so every library named is listed).
set -euo pipefail
program="${1:?usage: check-links.sh PROGRAM}"
needed="$(readelf -d "$program" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
if [[ -z "$needed" ]]; then
  echo "$program: readelf lists no NEEDED library; fix: build it as a dynamic executable" >&2
  exit 1
fi
# the reading itself works: the scenario's YAML library is on rg_hw's link line
if ! grep -q '^libyaml-cpp' <<<"$needed"; then
  echo "$program: no libyaml-cpp among its libraries ($(tr '\n' ' ' <<<"$needed")); fix: check-links.sh reads the wrong program" >&2
  exit 1
fi
broken=0
while IFS= read -r lib; do
  if [[ "$lib" =~ ^lib(mujoco|cairo|nlopt|OSMesa|GL|EGL|glfw|png) ]]; then
    echo "$program: needs $lib, which the CAN backend's layers may not link; fix: the library of the layer that uses it, not rg_hw (docs/design.md, \"Layers\")" >&2
    broken=1
  fi
done <<<"$needed"
exit "$broken"
