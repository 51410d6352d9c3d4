#!/usr/bin/env python3
"""Every row of issue 20 (performance II) in one short sitting.

    bench/issue20.py [ROUNDS]

Each round runs every row's command once, the rows in a rotated order
(round r starts at row r), so a change in the host's speed within the
sitting falls on every row alike; ROUNDS (default 5, at least 3) rounds
take one to three minutes. Prints a markdown table: each row's exact
command, the median (min - max) over the rounds, the goal, whether the
median meets it, and the host's steal while that row ran. Exits 0 when
every row is met and 1 otherwise, so a sitting can be repeated until the
host is quiet enough to say.

This machine's speed drifts by 2x from one hour to the next (the steal
column says how much of the time the hypervisor took), which is why the
rows are taken together: docs/performance.md, "Issue 20 in one script".

Needs the release build (target/release/cena and generator; CENA and
GENERATOR override), the course's teapot.patch ($CENA_SHARED/course,
default ../shared), and a 24-bit X display for the window rows: DISPLAY,
or else an Xvfb this script starts on a free display and stops at the end.
"""
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CENA = os.environ.get("CENA", os.path.join(ROOT, "target/release/cena"))
GENERATOR = os.environ.get("GENERATOR", os.path.join(ROOT, "target/release/generator"))
SHARED = os.environ.get("CENA_SHARED", os.path.join(ROOT, "..", "shared"))
BENCH = os.path.join(ROOT, "scenes/bench")
GRID = os.path.join(BENCH, "grid-64-animated.xml")
GRID_2021 = os.path.join(BENCH, "grid-64-animated-2021.xml")
SOLAR = os.path.join(BENCH, "solar-2021-kind.xml")
# The issue measured the 2021 engine at 31-36 fps on its own solar system;
# the goal is twice that. Its engine is not here, so the goal is fixed at
# twice the best of its range.
ENGINE_2021_FPS = 36.0


def cpu_times():
    """The machine's CPU counters (user nice system idle iowait irq softirq steal)."""
    with open("/proc/stat") as f:
        return [int(x) for x in f.readline().split()[1:9]]


def steal_share(deltas):
    """The hypervisor's share of the time the guest had work for."""
    busy = sum(d[0] + d[1] + d[2] + d[5] + d[6] + d[7] for d in deltas)
    stolen = sum(d[7] for d in deltas)
    return 100.0 * stolen / busy if busy else 0.0


def run_fps(argv):
    """Runs a `cena view --report-fps` or `cena bench`; its last `N fps` line."""
    out = subprocess.run(argv, capture_output=True, text=True)
    found = re.findall(r"^([0-9.]+) fps$", out.stdout, re.M)
    if out.returncode != 0 or not found:
        sys.exit(f"{' '.join(argv)} failed:\n{out.stderr}")
    return float(found[-1])


def run_once(argv, cwd):
    start = time.perf_counter()
    code = subprocess.run(argv, cwd=cwd, stdout=subprocess.DEVNULL).returncode
    wall = (time.perf_counter() - start) * 1e3
    if code != 0:
        sys.exit(f"{' '.join(argv)} failed")
    return wall


FIRST = {}  # the first of each back-to-back pair, by command


def run_ms(argv, cwd):
    """Runs a command in `cwd` twice in a row; the second run's wall time in
    milliseconds. The first is kept in FIRST: after the renderer's rows it
    pays for memory the guest has handed back to its host (free page
    reporting, docs/performance.md, fourteenth session), which the file's
    page cache and the generator's buffers must have backed again; run back
    to back, as `bench/generator.sh` does, the second does not."""
    first = run_once(argv, cwd)
    FIRST.setdefault(" ".join(argv[1:]), []).append(first)
    return run_once(argv, cwd)


def rows(work):
    """(label, shown command, unit, measure) for every timed command."""
    view = [CENA, "view", "--no-vsync", "--report-fps", "--frames", "300"]
    bench = [CENA, "bench", "--width", "1366", "--height", "768", "--frames", "150"]
    gen = os.path.basename(GENERATOR)
    return [
        ("solar, window", f"cena view {rel(SOLAR)} --no-vsync --report-fps --frames 300 --time 30",
         "fps", lambda: run_fps(view + [SOLAR, "--time", "30"])),
        ("grid, bench", f"cena bench {rel(GRID)} --width 1366 --height 768 --frames 150",
         "fps", lambda: run_fps(bench + [GRID])),
        ("grid 2021, bench", f"cena bench {rel(GRID_2021)} --width 1366 --height 768 --frames 150",
         "fps", lambda: run_fps(bench + [GRID_2021])),
        ("grid, window", f"cena view {rel(GRID)} --no-vsync --report-fps --frames 300",
         "fps", lambda: run_fps(view + [GRID])),
        ("box", f"{gen} box 2 500 b.3d", "ms",
         lambda: run_ms([GENERATOR, "box", "2", "500", "b.3d"], work)),
        ("teapot", f"{gen} patch teapot.patch 100 p.3d", "ms",
         lambda: run_ms([GENERATOR, "patch", "teapot.patch", "100", "p.3d"], work)),
        ("sphere", f"{gen} sphere 1 1000 1000 s.3d", "ms",
         lambda: run_ms([GENERATOR, "sphere", "1", "1000", "1000", "s.3d"], work)),
        ("cp", "cp s.3d copy.3d (copy.3d removed first)", "ms", lambda: cp(work)),
    ]


def cp(work):
    """`cp` of the sphere's file into a new file: what this hour's host takes
    to write that many bytes, for the sphere's row."""
    copy = os.path.join(work, "copy.3d")
    if os.path.exists(copy):
        os.remove(copy)
    return run_once(["cp", "s.3d", "copy.3d"], work)


def rel(path):
    return os.path.relpath(path, ROOT)


def start_display():
    """DISPLAY if set; else an Xvfb of our own on a free display number."""
    if os.environ.get("DISPLAY"):
        return None
    if not shutil.which("Xvfb"):
        sys.exit("issue20.py: no DISPLAY and no Xvfb (apt-get install -y xvfb)")
    for n in range(90, 120):
        if not os.path.exists(f"/tmp/.X11-unix/X{n}") and not os.path.exists(f"/tmp/.X{n}-lock"):
            xvfb = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1600x1000x24"],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            for _ in range(50):
                if os.path.exists(f"/tmp/.X11-unix/X{n}"):
                    break
                time.sleep(0.1)
            os.environ["DISPLAY"] = f":{n}"
            return xvfb
    sys.exit("issue20.py: no free X display number in :90-:119")


def stats(values):
    v = sorted(values)
    return statistics.median(v), f"{statistics.median(v):.1f} ({v[0]:.1f} – {v[-1]:.1f})"


def verdicts(med):
    """(goal, met) for each table row, from the medians."""
    return {
        "solar, window": (f"≥ {2 * ENGINE_2021_FPS:.0f} fps (2× the 2021 engine's 31–36)",
                          med["solar, window"] >= 2 * ENGINE_2021_FPS),
        "grid, bench": ("≥ 120 fps", med["grid, bench"] >= 120),
        "grid 2021, bench": (f"≥ 0.9× the `<world>` grid: {med['grid 2021, bench'] / med['grid, bench']:.2f}×",
                             med["grid 2021, bench"] >= 0.9 * med["grid, bench"]),
        "grid, window": (f"≥ 0.85× `cena bench`: {med['grid, window'] / med['grid, bench']:.2f}×",
                         med["grid, window"] >= 0.85 * med["grid, bench"]),
        "box": ("≤ 200 ms", med["box"] <= 200),
        "teapot": ("≤ 50 ms", med["teapot"] <= 50),
        "sphere": (f"≤ 6× `cp`: {med['sphere'] / med['cp']:.1f}×", med["sphere"] <= 6 * med["cp"]),
        "cp": ("(the sphere's gauge)", True),
    }


def main():
    rounds = max(3, int(sys.argv[1]) if len(sys.argv) > 1 else 5)
    for binary in (CENA, GENERATOR):
        if not os.access(binary, os.X_OK):
            sys.exit(f"issue20.py: {binary} missing (cargo build --release -p cena)")
    patch = os.path.join(SHARED, "course", "teapot.patch")
    if not os.path.isfile(patch):
        sys.exit(f"issue20.py: {patch} missing (set CENA_SHARED to the folder holding course/)")
    xvfb = start_display()
    work = tempfile.mkdtemp(prefix="cena-issue20-")
    try:
        shutil.copy(patch, work)
        table = rows(work)
        for _, _, _, measure in table:
            measure()  # warm: page cache, shader caches, the files written over
        values = {label: [] for label, *_ in table}
        stolen = {label: [] for label, *_ in table}
        began = time.strftime("%H:%M:%S")
        whole = cpu_times()
        for r in range(rounds):
            for i in range(len(table)):
                label, _, _, measure = table[(r + i) % len(table)]
                before = cpu_times()
                values[label].append(measure())
                stolen[label].append([b - a for a, b in zip(before, cpu_times())])
        ended = time.strftime("%H:%M:%S")
        total = [b - a for a, b in zip(whole, cpu_times())]
    finally:
        shutil.rmtree(work, ignore_errors=True)
        if xvfb:
            xvfb.terminate()
    med = {label: stats(v)[0] for label, v in values.items()}
    goals = verdicts(med)
    print(f"{rounds} rounds, {began}–{ended}, host steal over the sitting {steal_share([total]):.0f} %")
    print()
    print("| row | command | median (min – max) | goal | met | host steal |")
    print("|---|---|---:|---|---|---:|")
    for label, shown, unit, _ in table:
        goal, met = goals[label]
        print(f"| {label} | `{shown}` | {stats(values[label])[1]} {unit} | {goal} | "
              f"{'yes' if met else '**no**'} | {steal_share(stolen[label]):.0f} % |")
    print()
    print("The generator's rows are the second of two runs in a row; the first runs took:")
    for command, v in FIRST.items():
        print(f"- `{command}`: {stats(v)[1]} ms")
    return 0 if all(met for _, met in goals.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
