# Sourced by bench/window.sh and bench/window-levers.sh: the binary, the
# display check, and reading and summarising the runs' frame rates.
# Expects `root` (the repository) to be set.
cena="${CENA:-$root/target/release/cena}"
[ -x "$cena" ] || cargo build --release -p cena --manifest-path "$root/Cargo.toml"
[ -n "${DISPLAY:-}" ] || {
  echo "$(basename "$0"): no DISPLAY (start Xvfb :1 -screen 0 1600x1000x24)" >&2
  exit 2
}
# The `NNN.N fps` line both `cena view --report-fps` and `cena bench` end with.
fps() { grep -E '^[0-9.]+ fps$' | tail -1 | cut -d' ' -f1; }
# The window's size: the scene's <window>, as `cena inspect` reports it.
size() {
  "$cena" inspect "$1" 2>/dev/null | sed -n 's/^window \([0-9]*\)×\([0-9]*\).*/\1 \2/p' | head -1
}
# values... -> "median (min – max)"
stats() {
  python3 -c 'import sys,statistics as s; v=sorted(map(float,sys.argv[1:])); print(f"{s.median(v):.1f} ({v[0]:.1f} – {v[-1]:.1f})")' "$@"
}
# N values, then N more -> the first median over the second, two decimals.
ratio() {
  python3 -c 'import sys,statistics as s; n=len(sys.argv)//2; a=s.median(map(float,sys.argv[1:n+1])); b=s.median(map(float,sys.argv[n+1:])); print(f"{a/b:.2f}")' "$@"
}
