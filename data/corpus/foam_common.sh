# Shared helpers for the OpenFOAM cases of the corpus (sourced, not run).
# Every solver runs at the lowest priority and under a time bound.

set -euo pipefail

CORPUS_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
PY=/usr/bin/python3                       # Debian's python3 with python3-numpy, python3-vtk9
RUN_TIMEOUT="${RUN_TIMEOUT:-1200}"        # seconds per solver run

# Debian's openfoam package puts the applications on PATH; they find their global
# etc/ files (controlDict, cellModels) through WM_PROJECT_DIR.
if [ -z "${WM_PROJECT_DIR:-}" ]; then
    WM_PROJECT_DIR="$(dirname "$(dirname "$(dpkg -L openfoam libopenfoam 2>/dev/null \
        | grep -E '/etc/controlDict$' | head -n 1)")")"
    export WM_PROJECT_DIR
fi

# The tutorial directory of the openfoam-examples package, e.g.
#   foam_tutorial multiphase/interFoam/laminar/damBreak/damBreak
foam_tutorial() {
    local rel="$1" dir
    dir="$(dpkg -L openfoam-examples | grep -E "/examples/$rel\$" | head -n 1)"
    if [ -z "$dir" ] || [ ! -d "$dir" ]; then
        echo "tutorial $rel not found in the openfoam-examples package" >&2
        return 1
    fi
    echo "$dir"
}

# run_logged LOG CMD...: runs CMD niced and bounded, its output into LOG.
run_logged() {
    local log="$1"; shift
    echo "  running: $* (log $log)"
    if ! nice -n 19 timeout "$RUN_TIMEOUT" "$@" > "$log" 2>&1; then
        echo "  FAILED: $* (last lines of $log follow)" >&2
        tail -n 20 "$log" >&2
        return 1
    fi
}

# foam_set CASE ENTRY VALUE: sets one entry of system/controlDict.
foam_set() {
    (cd "$1" && foamDictionary system/controlDict -entry "$2" -set "$3" > /dev/null)
}

# One hex block of NX x NY x NZ cells spanning (0 0 0)-(LX LY LZ) (before scale),
# with the tutorial's patch names; front and back stay "defaultFaces" (empty) when
# EMPTY_FRONT_BACK=1, otherwise they become walls.
write_uniform_block() {
    local case="$1" scale="$2" lx="$3" ly="$4" lz="$5" nx="$6" ny="$7" nz="$8" empty="$9"
    local frontback=""
    if [ "$empty" != 1 ]; then
        frontback="
    frontAndBack
    {
        type wall;
        faces
        (
            (0 3 2 1)
            (4 5 6 7)
        );
    }"
    fi
    cat > "$case/system/blockMeshDict" <<EOD
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      blockMeshDict;
}

// One uniform block: the cells form a perfect lattice, numbered i + nx*(j + ny*k).
scale   $scale;

vertices
(
    (0 0 0)
    ($lx 0 0)
    ($lx $ly 0)
    (0 $ly 0)
    (0 0 $lz)
    ($lx 0 $lz)
    ($lx $ly $lz)
    (0 $ly $lz)
);

blocks
(
    hex (0 1 2 3 4 5 6 7) ($nx $ny $nz) simpleGrading (1 1 1)
);

edges
(
);

boundary
(
    leftWall
    {
        type wall;
        faces
        (
            (0 4 7 3)
        );
    }
    rightWall
    {
        type wall;
        faces
        (
            (1 2 6 5)
        );
    }
    lowerWall
    {
        type wall;
        faces
        (
            (0 1 5 4)
        );
    }
    atmosphere
    {
        type patch;
        faces
        (
            (3 7 6 2)
        );
    }$frontback
);

mergePatchPairs
(
);
EOD
}
