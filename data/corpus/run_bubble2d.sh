#!/bin/bash
# Gerris 2D rising bubble (Hysing et al. 2009, test case 1, see bubble2d.gfs) on a uniform
# level-LEVEL grid (2^LEVEL x 2^(LEVEL+1) cells). Writes
# OUTDIR/bubble2d-L<LEVEL>-t<T>.vti for T in 1 2 3 (materials liquid = T, bubble = 1 - T).
#   run_bubble2d.sh LEVEL OUTDIR
set -euo pipefail
CORPUS_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
PY=/usr/bin/python3
RUN_TIMEOUT="${RUN_TIMEOUT:-1200}"

LEVEL="${1:?usage: run_bubble2d.sh LEVEL OUTDIR}"
OUT="$(mkdir -p "${2:?usage: run_bubble2d.sh LEVEL OUTDIR}" && cd "$2" && pwd)"
TIMES="1 2 3"
NX=$(( 1 << LEVEL ))

WORK="$(mktemp -d -t vamir-bubble2d-XXXXXX)"
trap 'rm -rf "$WORK"' EXIT
sed -e "s/LEVEL/$LEVEL/" -e "s/TEND/3/" "$CORPUS_DIR/bubble2d.gfs" > "$WORK/bubble.gfs"

echo "Gerris rising bubble 2D, level $LEVEL (${NX}x$(( 2 * NX ))), in $WORK"
cd "$WORK"
start=$(date +%s)
echo "  running: gerris2D bubble.gfs (log log.gerris)"
if ! nice -n 19 timeout "$RUN_TIMEOUT" gerris2D bubble.gfs > log.gerris 2>&1; then
    echo "  FAILED: gerris2D (last lines of log.gerris follow)" >&2
    tail -n 20 log.gerris >&2
    exit 1
fi
echo "  gerris2D wall time: $(( $(date +%s) - start )) s"

for t in $TIMES; do
    nice -n 19 "$PY" "$CORPUS_DIR/gerris_to_vti.py" "bubble-$t.txt" "$NX" $(( 2 * NX )) \
        -0.5 -0.5 "$(awk -v n="$NX" 'BEGIN { printf "%.17g", 1 / n }')" \
        "$OUT/bubble2d-L$LEVEL-t$t.vti" T liquid bubble
done
