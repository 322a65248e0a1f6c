#!/bin/bash
# Regenerates the whole corpus: installs the solvers if missing (Debian 12 packages, as
# root), runs every case in a temporary directory (lowest priority, each run bounded),
# converts the volume fractions into the .vti files beside this script and prints the
# statistics table that README.md quotes.
#   make_corpus.sh [CASE ...]     CASE: dambreak96 dambreak192 dambreak4phase bubble2d dambreak3d
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
PY=/usr/bin/python3
CASES=("$@")
[ ${#CASES[@]} -gt 0 ] || CASES=(dambreak96 dambreak192 dambreak4phase bubble2d dambreak3d)

need=()
for p in openfoam openfoam-examples gerris libgfs-dev python3-numpy python3-vtk9; do
    dpkg -s "$p" > /dev/null 2>&1 || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y "${need[@]}"
fi

for c in "${CASES[@]}"; do
    start=$(date +%s)
    case "$c" in
        dambreak96)     bash "$HERE/run_dambreak.sh" 96 "$HERE" ;;
        dambreak192)    bash "$HERE/run_dambreak.sh" 192 "$HERE" ;;
        dambreak4phase) bash "$HERE/run_dambreak4phase.sh" 96 "$HERE" ;;
        bubble2d)       bash "$HERE/run_bubble2d.sh" 6 "$HERE" ;;
        dambreak3d)     bash "$HERE/run_dambreak3d.sh" 48 "$HERE" ;;
        *) echo "unknown case $c" >&2; exit 2 ;;
    esac
    echo "$c: $(( $(date +%s) - start )) s in all"
done

"$PY" "$HERE/stats.py" --markdown "$HERE"/*.vti
