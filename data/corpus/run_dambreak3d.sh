#!/bin/bash
# interFoam damBreak (laminar tutorial) made 3D: the tutorial's 0.584 m square section
# extruded to a 0.584 m cube, one uniform N x N x N block, walls front and back, and the
# tutorial's water column (0.146 m wide, 0.292 m high) filling only the back half of the
# depth (z < 0.292 m), so that it collapses in 3D. Writes
# OUTDIR/dambreak3d-N<N>-t<T>.vti for T in $TIMES (default 0.3 0.6).
#   run_dambreak3d.sh N OUTDIR
source "$(dirname "${BASH_SOURCE[0]}")/foam_common.sh"

N="${1:?usage: run_dambreak3d.sh N OUTDIR}"
OUT="$(mkdir -p "${2:?usage: run_dambreak3d.sh N OUTDIR}" && cd "$2" && pwd)"
TIMES="${TIMES:-0.3 0.6}"
END="${TIMES##* }"

WORK="$(mktemp -d -t vamir-dambreak3d-XXXXXX)"
trap 'rm -rf "$WORK"' EXIT
CASE="$WORK/damBreak3d"
cp -r "$(foam_tutorial multiphase/interFoam/laminar/damBreak/damBreak)" "$CASE"
chmod -R u+w "$CASE"
cp "$CASE/0/alpha.water.orig" "$CASE/0/alpha.water"
rm -f "$CASE/0/alpha.water.orig"

write_uniform_block "$CASE" 0.146 4 4 4 "$N" "$N" "$N" 0
# front and back are walls now: the tutorial's wall conditions, in place of "empty"
for field in U:noSlip p_rgh:fixedFluxPressure alpha.water:zeroGradient; do
    name="${field%%:*}" type="${field#*:}"
    value=""
    [ "$type" = fixedFluxPressure ] && value=" value uniform 0;"
    (cd "$CASE" && foamDictionary "0/$name" -entry boundaryField.defaultFaces -remove > /dev/null \
        && foamDictionary "0/$name" -entry boundaryField.frontAndBack \
            -add "{ type $type;$value }" > /dev/null)
done
sed -i 's/box (0 0 -1) (0.1461 0.292 1);/box (0 0 -1) (0.1461 0.292 0.2921);/' \
    "$CASE/system/setFieldsDict"
grep -q "0.2921" "$CASE/system/setFieldsDict" || { echo "setFieldsDict not as expected" >&2; exit 1; }
foam_set "$CASE" endTime "$END"
foam_set "$CASE" writeInterval 0.1
foam_set "$CASE" writeFormat ascii
foam_set "$CASE" writeCompression off

echo "interFoam damBreak 3D, uniform ${N}^3, in $CASE"
cd "$CASE"
run_logged log.blockMesh blockMesh
run_logged log.setFields setFields
run_logged log.writeCellCentres postProcess -func writeCellCentres -time 0
start=$(date +%s)
run_logged log.interFoam interFoam
echo "  interFoam wall time: $(( $(date +%s) - start )) s"

for t in $TIMES; do
    nice -n 19 "$PY" "$CORPUS_DIR/foam_to_vti.py" "$CASE" "$t" "$N" "$N" "$N" \
        0.584 0.584 0.584 "$OUT/dambreak3d-N$N-t$t.vti" water=alpha.water air=1-alpha.water
done
