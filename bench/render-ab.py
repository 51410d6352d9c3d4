#!/usr/bin/env python3
"""Alternated A/B of `cena bench` builds on one scene.

    bench/render-ab.py ROUNDS SCENE BINARY... [-- EXTRA BENCH ARGS]

Each round runs every binary once, in turn (the order reversed every other
round, so a drift of the host's speed within a round hits both alike):
`BINARY bench SCENE --width 1366 --height 768 --frames F --warmup 3 EXTRA`
with F from $FRAMES (default 40). Prints, per binary, the median and range
over the rounds of the frames per second and of the median GPU time
(timestamp queries, where the adapter has them). This machine's speed
drifts by 2x from one hour to the next, so only builds alternated in one
sitting compare (docs/performance.md, "One triangle per impostor").
"""
import os
import re
import statistics
import subprocess
import sys


def main() -> int:
    args = sys.argv[1:]
    extra = []
    if "--" in args:
        i = args.index("--")
        args, extra = args[:i], args[i + 1:]
    if len(args) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    rounds, scene, bins = int(args[0]), args[1], args[2:]
    frames = os.environ.get("FRAMES", "40")
    fps = {b: [] for b in bins}
    gpu = {b: [] for b in bins}
    for r in range(rounds):
        for b in bins if r % 2 == 0 else bins[::-1]:
            cmd = [b, "bench", scene, "--width", "1366", "--height", "768",
                   "--frames", frames, "--warmup", "3", *extra]
            out = subprocess.run(cmd, capture_output=True, text=True)
            found = re.findall(r"^([0-9.]+) fps$", out.stdout, re.M)
            if out.returncode != 0 or not found:
                print(f"{b}: failed\n{out.stderr}", file=sys.stderr)
                return 1
            fps[b].append(float(found[-1]))
            g = re.findall(r"gpu per frame: median ([0-9.]+) ms", out.stdout)
            if g:
                gpu[b].append(float(g[0]))
    for b in bins:
        v = sorted(fps[b])
        line = f"{b}: {statistics.median(v):.1f} fps ({v[0]:.1f} – {v[-1]:.1f})"
        if gpu[b]:
            g = sorted(gpu[b])
            line += f", GPU {statistics.median(g):.2f} ms ({g[0]:.2f} – {g[-1]:.2f})"
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
