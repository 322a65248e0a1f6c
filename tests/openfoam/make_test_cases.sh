#!/bin/bash
# Generates the small OpenFOAM cases of tests/openfoam/cases with Debian's `openfoam` package
# (OpenFOAM v1912): run it from anywhere; it replaces the cases folder. Every solver and utility
# runs under `timeout` and `nice -n 19`, and the cases stay small (a few hundred KB in all).
#
#   damBreak2d             interFoam, 20x20 cells, one block, obstacle removed, ascii, 3 times
#   damBreak2d_binary      the same case converted to binary by foamFormatConvert
#   damBreak2d_gzip        the same case converted to compressed ascii by foamFormatConvert
#   damBreak2d_decomposed  the same case decomposed on 2 processors (root keeps only 0)
#   damBreak2d/VTK         foamToVTK of its latest time, for readers of VTK files
#   graded3d               two graded blocks (simpleGrading != 1), phases in phaseProperties
#   box3d                  interFoam on a 6x6x6 cube, a few steps
#   split_cell             a 3x3x3 mesh whose first cell refineMesh split into 8
#   hole2d                 a 3x3 mesh without its middle cell (subsetMesh), as an obstacle leaves
#   multiphase2d           multiphaseInterFoam with 4 phases on 12x12 cells, a few steps
#
# `make_test_cases.sh --data` writes instead the case bundled for users, data/openfoam/damBreak:
# the same dam break on 32x32 cells, every 0.05 s up to 0.2 s, and foamToVTK of its latest time.
set -eu
here="$(cd "$(dirname "$0")" && pwd)"
out="$here/cases"

bashrc="$(dpkg -L openfoam | grep 'etc/bashrc$' | head -1)"
set +eu
# shellcheck disable=SC1090
source "$bashrc" 2> /dev/null
set -eu

run() { timeout 300 nice -n 19 "$@" > log.$1 2>&1 || { echo "failed: $* (see $PWD/log.$1)"; tail -20 log.$1; exit 1; }; }

header() {  # header CLASS OBJECT [LOCATION]
  printf 'FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       %s;\n' "$1"
  [ -n "${3:-}" ] && printf '    location    "%s";\n' "$3"
  printf '    object      %s;\n}\n' "$2"
}

control_dict() {  # control_dict SOLVER END_TIME DELTA_T WRITE_EVERY_N_STEPS
  header dictionary controlDict system
  cat <<EOF
application     $1;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         $2;
deltaT          $3;
writeControl    timeStep;
writeInterval   $4;
purgeWrite      0;
writeFormat     ascii;
writePrecision  6;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
adjustTimeStep  no;
maxCo           1;
maxAlphaCo      1;
maxDeltaT       1;
EOF
}

fv_schemes() {
  header dictionary fvSchemes system
  cat <<'EOF'
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U)  Gauss linearUpwind grad(U);
    div(phi,alpha)  Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
EOF
}

fv_solution() {  # fv_solution ALPHA_PATTERN N_ALPHA_SUBCYCLES
  header dictionary fvSolution system
  cat <<EOF
solvers
{
    "$1"
    {
        nAlphaCorr      2;
        nAlphaSubCycles $2;
        cAlpha          1;
        MULESCorr       yes;
        nLimiterIter    3;
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-8;
        relTol          0;
    }
    "pcorr.*" { solver PCG; preconditioner DIC; tolerance 1e-5; relTol 0; }
    p_rgh { solver PCG; preconditioner DIC; tolerance 1e-07; relTol 0.05; }
    p_rghFinal { \$p_rgh; relTol 0; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-06; relTol 0; }
}
PIMPLE
{
    momentumPredictor no;
    nOuterCorrectors 1;
    nCorrectors     3;
    nNonOrthogonalCorrectors 0;
}
relaxationFactors { equations { ".*" 1; } }
EOF
}

# block_mesh X Y Z NX NY NZ FRONT_BACK_TYPE: one uniform block [0,X]x[0,Y]x[0,Z], damBreak's
# patches (walls left, right, bottom; atmosphere on top) and front/back of the given type.
block_mesh() {
  header dictionary blockMeshDict system
  cat <<EOF
convertToMeters 1;
vertices
(
    (0 0 0) ($1 0 0) ($1 $2 0) (0 $2 0)
    (0 0 $3) ($1 0 $3) ($1 $2 $3) (0 $2 $3)
);
blocks ( hex (0 1 2 3 4 5 6 7) ($4 $5 $6) simpleGrading (1 1 1) );
boundary
(
    leftWall { type wall; faces ( (0 4 7 3) ); }
    rightWall { type wall; faces ( (2 6 5 1) ); }
    lowerWall { type wall; faces ( (1 5 4 0) ); }
    atmosphere { type patch; faces ( (3 7 6 2) ); }
    frontAndBack { type $7; faces ( (0 3 2 1) (4 5 6 7) ); }
);
EOF
}

transport_two_phase() {
  header dictionary transportProperties constant
  cat <<'EOF'
phases (water air);
water { transportModel Newtonian; nu 1e-06; rho 1000; }
air { transportModel Newtonian; nu 1.48e-05; rho 1; }
sigma 0.07;
EOF
}

common_constant() {  # gravity and laminar flow
  { header uniformDimensionedVectorField g constant
    echo 'dimensions [0 1 -2 0 0 0 0];'; echo 'value (0 -9.81 0);'; } > constant/g
  { header dictionary turbulenceProperties constant
    echo 'simulationType laminar;'; } > constant/turbulenceProperties
}

# field CLASS NAME INTERNAL FRONT_BACK_TYPE WALL_BC ATMOSPHERE_BC
field() {
  header "$1" "$2" 0
  case "$1" in
    volVectorField) echo 'dimensions [0 1 -1 0 0 0 0];' ;;
    *) if [ "$2" = p_rgh ]; then echo 'dimensions [1 -1 -2 0 0 0 0];'; else echo 'dimensions [0 0 0 0 0 0 0];'; fi ;;
  esac
  cat <<EOF
internalField   $3;
boundaryField
{
    "(leftWall|rightWall|lowerWall)" { $5 }
    atmosphere { $6 }
    frontAndBack { $([ "$4" = empty ] && echo "type empty;" || echo "$5") }
}
EOF
}

initial_fields() {  # initial_fields FRONT_BACK_TYPE PHASE...
  local fb=$1; shift
  for phase in "$@"; do
    # Air enters through the atmosphere, every other phase leaves it.
    local inflow=0
    [ "$phase" = air ] && inflow=1
    field volScalarField "alpha.$phase" "uniform $inflow" "$fb" "type zeroGradient;" \
      "type inletOutlet; inletValue uniform $inflow; value uniform $inflow;" > "0/alpha.$phase"
  done
  field volVectorField U "uniform (0 0 0)" "$fb" "type noSlip;" \
    "type pressureInletOutletVelocity; value uniform (0 0 0);" > 0/U
  field volScalarField p_rgh "uniform 0" "$fb" "type fixedFluxPressure; value uniform 0;" \
    "type totalPressure; p0 uniform 0;" > 0/p_rgh
}

# Keeps only the fields the tests read, so the cases stay small: every alpha field, and U and
# p_rgh in the latest time when the first argument is "with_flow".
prune_times() {
  local flow=$1; shift
  local latest="${*: -1}"
  for t in "$@"; do
    for f in "$t"/*; do
      case "$(basename "$f")" in
        alpha.*.orig | alphaPhi*) rm -rf "$f" ;;
        alpha.*) ;;
        U | p_rgh) [ "$flow" = with_flow ] && [ "$t" = "$latest" ] || rm -rf "$f" ;;
        *) rm -rf "$f" ;;
      esac
    done
  done
}

new_case() {
  rm -rf "$1"; mkdir -p "$1/system" "$1/constant" "$1/0"; cd "$1"
}

dam_break_2d() {
  new_case "$out/damBreak2d"
  control_dict interFoam 0.05 0.0025 10 > system/controlDict
  fv_schemes > system/fvSchemes
  fv_solution "alpha.water.*" 1 > system/fvSolution
  block_mesh 0.584 0.584 0.0146 20 20 1 empty > system/blockMeshDict
  transport_two_phase > constant/transportProperties
  common_constant
  initial_fields empty water
  { header dictionary setFieldsDict system
    cat <<'EOF'
defaultFieldValues ( volScalarFieldValue alpha.water 0 );
regions ( boxToCell { box (0 0 -1) (0.1461 0.292 1); fieldValues ( volScalarFieldValue alpha.water 1 ); } );
EOF
  } > system/setFieldsDict
  run blockMesh
  run setFields
  run interFoam
  prune_times with_flow 0 0.025 0.05
  run foamToVTK -latestTime -fields '(alpha.water)' -no-boundary -no-point-data -ascii
  rm -f log.*
}

dam_break_data() {
  new_case "$here/../../data/openfoam/damBreak"
  control_dict interFoam 0.2 0.001 50 > system/controlDict
  fv_schemes > system/fvSchemes
  fv_solution "alpha.water.*" 1 > system/fvSolution
  block_mesh 0.584 0.584 0.0146 32 32 1 empty > system/blockMeshDict
  transport_two_phase > constant/transportProperties
  common_constant
  initial_fields empty water
  { header dictionary setFieldsDict system
    cat <<'EOF'
defaultFieldValues ( volScalarFieldValue alpha.water 0 );
regions ( boxToCell { box (0 0 -1) (0.1461 0.292 1); fieldValues ( volScalarFieldValue alpha.water 1 ); } );
EOF
  } > system/setFieldsDict
  run blockMesh
  run setFields
  run interFoam
  prune_times with_flow 0 0.05 0.1 0.15 0.2
  run foamToVTK -latestTime -fields '(alpha.water)' -no-boundary -no-point-data
  rm -f log.*
}

converted_copy() {  # converted_copy NAME FORMAT COMPRESSION
  rm -rf "$out/$1"; cp -r "$out/damBreak2d" "$out/$1"; cd "$out/$1"
  rm -rf VTK
  sed -i "s/^writeFormat .*/writeFormat     $2;/; s/^writeCompression .*/writeCompression $3;/" \
    system/controlDict
  run foamFormatConvert
  # foamFormatConvert leaves the uncompressed originals beside the .gz files it writes.
  if [ "$3" = on ]; then
    for f in $(find . -name '*.gz'); do rm -f "${f%.gz}"; done
  fi
  rm -f log.*
}

decomposed_copy() {
  rm -rf "$out/damBreak2d_decomposed"; cp -r "$out/damBreak2d" "$out/damBreak2d_decomposed"
  cd "$out/damBreak2d_decomposed"
  rm -rf VTK
  { header dictionary decomposeParDict system
    cat <<'EOF'
numberOfSubdomains 2;
method simple;
simpleCoeffs { n (2 1 1); delta 0.001; }
EOF
  } > system/decomposeParDict
  run decomposePar -time '0:'
  # A case run in parallel has its later times only in the processor directories; the root mesh
  # and the addressing other than cellProcAddressing go to keep the copy small.
  rm -rf 0.025 0.05 constant/polyMesh
  rm -f processor*/constant/polyMesh/{face,point,boundary}ProcAddressing
  rm -f log.*
}

graded_3d() {
  new_case "$out/graded3d"
  control_dict interFoam 1 1 1 > system/controlDict
  fv_schemes > system/fvSchemes
  fv_solution "alpha.water.*" 1 > system/fvSolution
  { header dictionary blockMeshDict system
    cat <<'EOF'
convertToMeters 1;
vertices
(
    (0 0 0) (1 0 0) (1 2 0) (0 2 0) (0 0 1.5) (1 0 1.5) (1 2 1.5) (0 2 1.5)
    (1.6 0 0) (1.6 2 0) (1.6 0 1.5) (1.6 2 1.5)
);
blocks
(
    hex (0 1 2 3 4 5 6 7) (4 5 3) simpleGrading (3 0.5 2)
    hex (1 8 9 2 5 10 11 6) (3 5 3) simpleGrading (1 0.5 2)
);
boundary
(
    leftWall { type wall; faces ( (0 4 7 3) ); }
    rightWall { type wall; faces ( (9 11 10 8) ); }
    lowerWall { type wall; faces ( (1 5 4 0) (8 10 5 1) ); }
    atmosphere { type patch; faces ( (3 7 6 2) (2 6 11 9) ); }
    frontAndBack { type wall; faces ( (0 3 2 1) (1 2 9 8) (4 5 6 7) (5 10 11 6) ); }
);
EOF
  } > system/blockMeshDict
  { header dictionary phaseProperties constant
    echo 'phases (liquid gas);'; } > constant/phaseProperties
  initial_fields wall liquid
  { header dictionary setFieldsDict system
    cat <<'EOF'
defaultFieldValues ( volScalarFieldValue alpha.liquid 0 );
regions ( boxToCell { box (-1 -1 -1) (0.8 1.1 0.9); fieldValues ( volScalarFieldValue alpha.liquid 1 ); } );
EOF
  } > system/setFieldsDict
  run blockMesh
  run setFields
  rm -f log.*
}

box_3d() {
  new_case "$out/box3d"
  control_dict interFoam 0.02 0.002 5 > system/controlDict
  fv_schemes > system/fvSchemes
  fv_solution "alpha.water.*" 1 > system/fvSolution
  block_mesh 0.1 0.1 0.1 6 6 6 wall > system/blockMeshDict
  transport_two_phase > constant/transportProperties
  common_constant
  initial_fields wall water
  { header dictionary setFieldsDict system
    cat <<'EOF'
defaultFieldValues ( volScalarFieldValue alpha.water 0 );
regions ( sphereToCell { origin (0.05 0.05 0.05); radius 0.03; fieldValues ( volScalarFieldValue alpha.water 1 ); } );
EOF
  } > system/setFieldsDict
  run blockMesh
  run setFields
  run interFoam
  prune_times alpha_only 0 0.01 0.02
  rm -f log.*
}

split_cell() {
  new_case "$out/split_cell"
  control_dict interFoam 1 1 1 > system/controlDict
  fv_schemes > system/fvSchemes
  fv_solution "alpha.water.*" 1 > system/fvSolution
  block_mesh 1 1 1 3 3 3 wall > system/blockMeshDict
  transport_two_phase > constant/transportProperties
  { header dictionary topoSetDict system
    cat <<'EOF'
actions ( { name c0; type cellSet; action new; source boxToCell; box (0 0 0) (0.3 0.3 0.3); } );
EOF
  } > system/topoSetDict
  { header dictionary refineMeshDict system
    cat <<'EOF'
set c0;
coordinateSystem global;
globalCoeffs { tan1 (1 0 0); tan2 (0 1 0); }
directions ( tan1 tan2 normal );
useHexTopology true;
geometricCut false;
writeMesh false;
EOF
  } > system/refineMeshDict
  run blockMesh
  run topoSet
  run refineMesh -overwrite -dict system/refineMeshDict
  rm -rf constant/polyMesh/sets constant/polyMesh/*Level* constant/polyMesh/*Zones*
  rm -f constant/polyMesh/cellMap constant/polyMesh/faceMap constant/polyMesh/pointMap
  initial_fields wall water
  rm -f log.*
}

hole_2d() {
  new_case "$out/hole2d"
  control_dict interFoam 1 1 1 > system/controlDict
  fv_schemes > system/fvSchemes
  fv_solution "alpha.water.*" 1 > system/fvSolution
  block_mesh 3 3 1 3 3 1 empty > system/blockMeshDict
  transport_two_phase > constant/transportProperties
  { header dictionary topoSetDict system
    cat <<'EOF'
actions
(
    { name kept; type cellSet; action new; source boxToCell; box (1.1 1.1 -1) (1.9 1.9 2); }
    { name kept; type cellSet; action invert; }
);
EOF
  } > system/topoSetDict
  run blockMesh
  run topoSet
  run subsetMesh kept -overwrite
  rm -rf constant/polyMesh/sets constant/polyMesh/*Zones
  initial_fields empty water
  rm -f log.*
}

multiphase_2d() {
  new_case "$out/multiphase2d"
  control_dict multiphaseInterFoam 0.004 0.001 2 > system/controlDict
  fv_schemes > system/fvSchemes
  fv_solution "alpha.*" 2 > system/fvSolution
  block_mesh 0.584 0.584 0.0146 12 12 1 empty > system/blockMeshDict
  { header dictionary transportProperties constant
    cat <<'EOF'
phases
(
    water { transportModel Newtonian; nu 1e-06; rho 1000; }
    oil { transportModel Newtonian; nu 1e-06; rho 500; }
    mercury { transportModel Newtonian; nu 1.125e-07; rho 13529; }
    air { transportModel Newtonian; nu 1.48e-05; rho 1; }
);
sigmas
(
    (air water) 0.07 (air oil) 0.07 (air mercury) 0.07
    (water oil) 0.07 (water mercury) 0.07 (oil mercury) 0.07
);
EOF
  } > constant/transportProperties
  common_constant
  initial_fields empty water oil mercury air
  { header dictionary setFieldsDict system
    cat <<'EOF'
defaultFieldValues
(
    volScalarFieldValue alpha.air 1 volScalarFieldValue alpha.water 0
    volScalarFieldValue alpha.oil 0 volScalarFieldValue alpha.mercury 0
);
regions
(
    boxToCell { box (0 0 -1) (0.1461 0.292 1); fieldValues ( volScalarFieldValue alpha.water 1
        volScalarFieldValue alpha.oil 0 volScalarFieldValue alpha.mercury 0 volScalarFieldValue alpha.air 0 ); }
    boxToCell { box (0.1461 0 -1) (0.2922 0.292 1); fieldValues ( volScalarFieldValue alpha.water 0
        volScalarFieldValue alpha.oil 1 volScalarFieldValue alpha.mercury 0 volScalarFieldValue alpha.air 0 ); }
    boxToCell { box (0 0 -1) (0.1461 0.1 1); fieldValues ( volScalarFieldValue alpha.water 0
        volScalarFieldValue alpha.oil 0 volScalarFieldValue alpha.mercury 1 volScalarFieldValue alpha.air 0 ); }
);
EOF
  } > system/setFieldsDict
  run blockMesh
  run setFields
  run multiphaseInterFoam
  prune_times alpha_only 0 0.002 0.004
  rm -f log.*
}

if [ "${1:-}" = --data ]; then
  dam_break_data
  du -sh "$here/../../data/openfoam/damBreak"
  exit 0
fi
mkdir -p "$out"
dam_break_2d
converted_copy damBreak2d_binary binary off
converted_copy damBreak2d_gzip ascii on
decomposed_copy
graded_3d
box_3d
split_cell
hole_2d
multiphase_2d
du -sh "$out"
