#!/bin/bash
# interFoam damBreak (laminar tutorial) on one uniform N x N block, the tutorial's small
# obstacle removed; 2D (one cell thick, empty front and back). Writes
# OUTDIR/dambreak-N<N>-t<T>.vti for T in 0.4 0.6 0.8.
#   run_dambreak.sh N OUTDIR
source "$(dirname "${BASH_SOURCE[0]}")/foam_common.sh"

N="${1:?usage: run_dambreak.sh N OUTDIR}"
OUT="$(mkdir -p "${2:?usage: run_dambreak.sh N OUTDIR}" && cd "$2" && pwd)"
TIMES="0.4 0.6 0.8"

WORK="$(mktemp -d -t vamir-dambreak-XXXXXX)"
trap 'rm -rf "$WORK"' EXIT
CASE="$WORK/damBreak"
cp -r "$(foam_tutorial multiphase/interFoam/laminar/damBreak/damBreak)" "$CASE"
chmod -R u+w "$CASE"
cp "$CASE/0/alpha.water.orig" "$CASE/0/alpha.water"

# The tutorial's domain is 4 x 4 x 0.1 units scaled by 0.146 m (0.584 m square).
write_uniform_block "$CASE" 0.146 4 4 0.1 "$N" "$N" 1 1
foam_set "$CASE" endTime 0.8
foam_set "$CASE" writeInterval 0.1
foam_set "$CASE" writeFormat ascii
foam_set "$CASE" writeCompression off

echo "interFoam damBreak, uniform ${N}x${N}, in $CASE"
cd "$CASE"
run_logged log.blockMesh blockMesh
run_logged log.setFields setFields
run_logged log.writeCellCentres postProcess -func writeCellCentres -time 0
start=$(date +%s)
run_logged log.interFoam interFoam
echo "  interFoam wall time: $(( $(date +%s) - start )) s"

for t in $TIMES; do
    nice -n 19 "$PY" "$CORPUS_DIR/foam_to_vti.py" "$CASE" "$t" "$N" "$N" 1 \
        0.584 0.584 0.0146 "$OUT/dambreak-N$N-t$t.vti" water=alpha.water air=1-alpha.water
done
