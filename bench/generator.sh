#!/usr/bin/env bash
# Issue 20's generator rows, measured the way docs/performance.md reports
# them: each command run ROUNDS times (default 15) in one sitting, every
# binary given alternated with the others (the order reversed every round),
# each run's wall time from Python's perf_counter around the process, and
# `cp` of the sphere's and the teapot's files timed in the same sitting
# (the teapot's as a gauge of the hour: the host's speed drifts 2x), and
# the host's steal time for each row (from /proc/stat: the share of the
# time the guest had work for that the hypervisor gave to others). Each
# cell is the wall time's median (min – max) and the median CPU time (user
# and system over all threads), which moves less with the host's hour.
#
#   bench/generator.sh [ROUNDS] [BINARY...]
#
# BINARY defaults to target/release/generator (built if missing); give a
# baseline's copy too to compare. The teapot runs over its previous
# output (as a user regenerating a model does), into a file removed,
# untimed, just before, and after 3 s idle (a third of the rounds): on
# this VM the guest gives freed memory back to its host after about two
# seconds, and a first run pays to have it backed again. Needs python3
# and the course's teapot.patch ($CENA_SHARED/course, default ../shared).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rounds="${1:-15}"
shift || true
if [ $# -eq 0 ]; then
  [ -x "$root/target/release/generator" ] ||
    cargo build --release -p cena --bin generator --manifest-path "$root/Cargo.toml"
  set -- "$root/target/release/generator"
fi
shared="${CENA_SHARED:-$root/../shared}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$shared/course/teapot.patch" "$work/"
# Binaries by absolute path: the timing runs in the temporary folder.
bins=()
for b in "$@"; do bins+=("$(realpath "$b")"); done
python3 - "$work" "$rounds" "${bins[@]}" <<'EOF'
import os, statistics, subprocess, sys, time

work, rounds, bins = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
PAUSE = 3.0
os.chdir(work)
rows = [
    ("generator patch teapot.patch 100 p.3d", ["patch", "teapot.patch", "100", "p.3d"], False),
    ("the same into a new file (p.3d removed first)", ["patch", "teapot.patch", "100", "p.3d"], True),
    ("the same after 3 s idle (as a first run)", ["patch", "teapot.patch", "100", "p.3d"], "pause"),
    ("generator box 2 500 b.3d", ["box", "2", "500", "b.3d"], False),
    ("generator sphere 1 1000 1000 s.3d", ["sphere", "1", "1000", "1000", "s.3d"], False),
]

def run(argv, fresh):
    if fresh == "pause":
        # Long enough for the guest to hand the last run's freed memory
        # back to the host (free page reporting), as before a user's run.
        time.sleep(PAUSE)
    elif fresh and os.path.exists(argv[-1]):
        os.remove(argv[-1])
    t = time.perf_counter()
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL)
    _, status, use = os.wait4(p.pid, 0)
    wall = (time.perf_counter() - t) * 1e3
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(argv)} failed")
    # The CPU time the command used (user and system, every thread). A
    # guest's scheduler leaves out what the hypervisor took, so this moves
    # less with the host's hour than the wall time does.
    CPU.append((use.ru_utime + use.ru_stime) * 1e3)
    return wall

def cpu_times():
    # The machine's CPU counters (user nice system idle iowait irq softirq
    # steal), or None off Linux.
    try:
        with open("/proc/stat") as f:
            return [int(x) for x in f.readline().split()[1:9]]
    except (OSError, ValueError):
        return None

def steal(before, after):
    # What the hypervisor took while the guest had work: its steal time as
    # a share of busy time plus steal. On this VM the slow hours are this.
    if before is None or after is None:
        return "—"
    d = [b - a for a, b in zip(before, after)]
    busy = d[0] + d[1] + d[2] + d[5] + d[6] + d[7]
    return f"{100 * d[7] / busy:.0f} %" if busy else "—"

CPU = []  # each run's CPU time, in order, for `fmt`

def fmt(v, cpu=None):
    v = sorted(v)
    text = f"{statistics.median(v):.1f} ms ({v[0]:.1f} – {v[-1]:.1f})"
    return text + (f", CPU {statistics.median(cpu):.0f} ms" if cpu else "")

names = [os.path.basename(b) for b in bins]
print(f"{rounds} rounds, alternated; load {os.getloadavg()[0]:.2f}")
print("| command | " + " | ".join(names) + " | host steal |")
print("|---|" + "---:|" * (len(bins) + 1))
sitting = cpu_times()
medians = {}
for label, args, fresh in rows:
    times = {b: [] for b in bins}
    cpu = {b: [] for b in bins}
    start = cpu_times()
    for b in bins:
        run([b] + args, fresh)  # warm the page cache and the file
    # The paused row sleeps before every run: a third of the rounds.
    for r in range(max(3, rounds // 3) if fresh == "pause" else rounds):
        for b in bins if r % 2 == 0 else bins[::-1]:
            times[b].append(run([b] + args, fresh))
            cpu[b].append(CPU[-1])
    print(f"| `{label}` | " + " | ".join(fmt(times[b], cpu[b]) for b in bins) + f" | {steal(start, cpu_times())} |")
    medians[label] = {b: statistics.median(times[b]) for b in bins}
def against_cp(name, path, row):
    # cp of the file the row wrote, in the same sitting: how fast this
    # hour's host writes that many bytes, beside what the generator took.
    # Into a new file (the last copy removed, untimed): over an old one,
    # ext4 writes the truncated file's data out at close (auto_da_alloc),
    # which made cp of the teapot's file 3x slower.
    start = cpu_times()
    cp = [run(["cp", path, "copy.3d"], True) for _ in range(rounds)]
    size = os.path.getsize(path) / 1e6
    print(f"| `cp {path} copy.3d` ({size:.1f} MB) | " + " | ".join([fmt(cp)] * len(bins)) + f" | {steal(start, cpu_times())} |")
    ratio = medians[row]
    print(f"| the {name} against `cp` | " + " | ".join(f"{ratio[b] / statistics.median(cp):.1f}×" for b in bins) + " | |")

against_cp("sphere", "s.3d", rows[-1][0])
against_cp("teapot", "p.3d", rows[0][0])
print(f"load {os.getloadavg()[0]:.2f}; host steal over the sitting {steal(sitting, cpu_times())}")
EOF
