#!/bin/bash
# doc/parallel.md, "Strong scaling on this machine": the cases it measures.
# parallelScalingCase.sh NAME DIM DX ENDTIME: a water column (half the tank's length, 2/3 its height) in a box, deltaALESPH
name=$1; dim=$2; dx=$3; end=$4
export PATH="$(cd "$(dirname "$0")/.." && pwd)/platforms/bin:$PATH" OMP_NUM_THREADS=1
rm -rf "$name"; mkdir -p "$name/system" "$name/constant"; cd "$name" || exit 1
z=0; [ $dim = 3 ] && z=0.04
bc="xMin wall; xMax wall; yMin wall; yMax wall;"; [ $dim = 3 ] && bc="$bc zMin wall; zMax wall;"
hdr() { echo "FoamFile { version 2.0; format ascii; class dictionary; object $1; }"; }
{ hdr blockParticlesDict; echo "dimension $dim; dx $dx; tank { min (0 0 0); max (0.08 0.06 $z); boundary { $bc } } regions { water { type box; min (0 0 0); max (0.04 0.04 $z); } }"; } > system/blockParticlesDict
{ hdr transportProperties; echo "rho0 1000; nu 1e-6; c0 10;"; } > constant/transportProperties
{ hdr g; echo "value (0 -9.81 0);"; } > constant/g
{ hdr sphSchemes; echo '#includeEtc "caseDicts/sphSchemes/deltaALESPH"'; echo "particleShifting { Uref 0.6; }"; } > system/sphSchemes
{ hdr controlDict; echo "startFrom latestTime; endTime $end; deltaT 1e-5; writeControl timeStep; writeInterval 100000; writeFormat binary; functions { energy { type energy; writeControl timeStep; writeInterval 1; } }"; } > system/controlDict
{ hdr decomposeParDict; echo "numberOfSubdomains 2; method bisection;"; } > system/decomposeParDict
blockParticles > log.blockParticles 2>&1 || tail log.blockParticles
sphFlow -dry-run 2>&1 | grep -i "particles\|memory\|peak" | head -5
