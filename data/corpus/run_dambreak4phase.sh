#!/bin/bash
# multiphaseInterFoam damBreak4phase (water, oil, mercury, air; laminar tutorial) on one
# uniform N x N block, the tutorial's small obstacle removed; 2D (one cell thick, empty
# front and back). Writes OUTDIR/dambreak4phase-N<N>-t<T>.vti for T in 0.5 0.8.
#   run_dambreak4phase.sh N OUTDIR
source "$(dirname "${BASH_SOURCE[0]}")/foam_common.sh"

N="${1:?usage: run_dambreak4phase.sh N OUTDIR}"
OUT="$(mkdir -p "${2:?usage: run_dambreak4phase.sh N OUTDIR}" && cd "$2" && pwd)"
TIMES="0.5 0.8"

WORK="$(mktemp -d -t vamir-dambreak4phase-XXXXXX)"
trap 'rm -rf "$WORK"' EXIT
CASE="$WORK/damBreak4phase"
cp -r "$(foam_tutorial multiphase/multiphaseInterFoam/laminar/damBreak4phase)" "$CASE"
chmod -R u+w "$CASE"
cp -r "$CASE/0.orig" "$CASE/0"

write_uniform_block "$CASE" 0.146 4 4 0.1 "$N" "$N" 1 1
foam_set "$CASE" endTime 0.8
foam_set "$CASE" writeInterval 0.1
foam_set "$CASE" writeFormat ascii
foam_set "$CASE" writeCompression off

echo "multiphaseInterFoam damBreak4phase, uniform ${N}x${N}, in $CASE"
cd "$CASE"
run_logged log.blockMesh blockMesh
run_logged log.setFields setFields
run_logged log.writeCellCentres postProcess -func writeCellCentres -time 0
start=$(date +%s)
run_logged log.multiphaseInterFoam multiphaseInterFoam
echo "  multiphaseInterFoam wall time: $(( $(date +%s) - start )) s"

for t in $TIMES; do
    nice -n 19 "$PY" "$CORPUS_DIR/foam_to_vti.py" "$CASE" "$t" "$N" "$N" 1 \
        0.584 0.584 0.0146 "$OUT/dambreak4phase-N$N-t$t.vti" \
        water=alpha.water oil=alpha.oil mercury=alpha.mercury air=alpha.air
done
