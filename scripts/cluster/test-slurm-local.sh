#!/usr/bin/env bash
# scripts/cluster/slurm_grid.sh on a real Slurm: a one-node cluster on this machine.
#   sudo scripts/cluster/test-slurm-local.sh [SHARDS]     (default 4 array tasks)
# Installs Debian's slurmctld, slurmd and munge if missing (apt; root), starts munged, slurmctld
# and slurmd from a generated slurm.conf in a temporary directory (localhost only, their own
# ports, sockets and state: nothing under /etc is changed), submits the 25 mm study as an array
# job, waits, merges the shards with `reflexgrasp merge` and checks the merged outputs are
# byte-identical to one `reflexgrasp grid` run of the same study. The daemons it started are
# stopped on every way out. Exit 0: identical; 1: a difference or a failed job; 2: bad set-up.
# Not in CI: it needs root, installs system daemons, and takes about two study run times.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cli="${RG_BUILD_DIR:-$root/build}/reflexgrasp"
shards="${1:-4}"
study=(--scenario scenarios/grid_cup.yaml --set grid.step=0.025)
fail() {
  echo "test-slurm-local.sh: $1" >&2
  exit 2
}
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "SHARDS $shards: expected a positive number of array tasks"
[ "$(id -u)" -eq 0 ] || fail "needs root (apt, and the daemons run as root); fix: sudo $0"
[ -x "$cli" ] || fail "no $cli; fix: scripts/build.sh first (or set RG_BUILD_DIR)"
start=$SECONDS

missing=()
for p in slurmctld slurmd slurm-client munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "test-slurm-local.sh: installing ${missing[*]}" >&2
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

tmp="$(mktemp -d "${TMPDIR:-/tmp}/rg-slurm.XXXXXX")"
pids=()
cleanup() {
  local code=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  if [ "$code" -eq 0 ]; then rm -rf "$tmp"; else echo "test-slurm-local.sh: logs kept in $tmp" >&2; fi
}
trap cleanup EXIT
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/logs"
chmod 711 "$tmp"  # munged wants its socket's directories searchable by all

# munge: a fresh key, its own socket
head -c 1024 /dev/urandom >"$tmp/munge.key"
chmod 400 "$tmp/munge.key"
munged --foreground --force --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/logs/munged.log" --seed-file="$tmp/munged.seed" \
  >"$tmp/logs/munged.stderr" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge.socket" ] || fail "munged did not start; see $tmp/logs/munged.log"

# ports nobody listens on (another test of this kind may run)
port=$((20000 + RANDOM % 20000))
while ss -ltn | grep -qE ":($port|$((port + 1)))\b"; do port=$((port + 2)); done
host="$(hostname -s)"
node="$(slurmd -C | head -1)"  # NodeName=HOST CPUs=... RealMemory=...: this machine as it is
cat >"$tmp/slurm.conf" <<CONF
ClusterName=rglocal
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/logs/slurmctld.log
SlurmdLogFile=$tmp/logs/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
MailProg=/bin/true
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=rgtest Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
# in the foreground (-D) so their pids are ours to stop; -c: no state from an earlier run
slurmctld -D -c -f "$SLURM_CONF" >"$tmp/logs/slurmctld.stderr" 2>&1 &
pids+=($!)
slurmd -D -N "$host" -f "$SLURM_CONF" >"$tmp/logs/slurmd.stderr" 2>&1 &
pids+=($!)
for _ in $(seq 60); do
  [ "$(sinfo -h -o %T 2>/dev/null)" = "idle" ] && break
  sleep 1
done
[ "$(sinfo -h -o %T 2>/dev/null)" = "idle" ] || fail "the node did not come up; see $tmp/logs"
echo "test-slurm-local.sh: one-node Slurm up in $((SECONDS - start)) s (ports $port, $((port + 1)))"

# the array job, one CPU per task so the node runs as many at once as it has CPUs
out="$tmp/study"
submitted=$SECONDS
cd "$root"
sbatch --wait --array="0-$((shards - 1))" --cpus-per-task=1 --output="$tmp/logs/task_%a.out" \
  --export=ALL,RG_CLI="$cli" scripts/cluster/slurm_grid.sh "${study[1]}" "$out" "${study[@]:2}" ||
  {
    echo "test-slurm-local.sh: the array job failed:" >&2
    tail -n 5 "$tmp"/logs/task_*.out >&2
    exit 1
  }
array_s=$((SECONDS - submitted))
"$cli" merge "$out"/shard_* --out "$out/merged" >/dev/null

single=$SECONDS
"$cli" grid "${study[@]}" --jobs "$(nproc)" --quiet --out "$tmp/single" >/dev/null
single_s=$((SECONDS - single))
status=0
for f in trials.csv summary.json grid.png grid.svg scenario.yaml; do
  if cmp -s "$out/merged/$f" "$tmp/single/$f"; then
    echo "  $f: identical"
  else
    echo "  $f: DIFFERS between the merged shards and the single run" >&2
    status=1
  fi
done
echo "test-slurm-local.sh: $shards array tasks in ${array_s} s, the single run in ${single_s} s;" \
  "$((SECONDS - start)) s in all"
exit $status
