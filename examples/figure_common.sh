# Sourced by examples/figN/run.sh [quick|full] [OUTDIR]: checks the mode, sets here, root, out and G
# (the release binary), and offers fit_points DIR (granflux fit on every point of a sweep's workdir).
set -euo pipefail
mode="${1:-quick}"
case "$mode" in
  quick | full) ;;
  *) echo "usage: $0 [quick|full] [OUTDIR]" >&2; exit 2 ;;
esac
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="${2:-$root/out}"
G="$root/build/release/app/granflux"
mkdir -p "$out"
fit_points() {
  for d in "$1"/point_*; do "$G" fit "$d/run.h5" -o "$d/fit.h5" --json >"$d/fit.json" 2>/dev/null; done
}
