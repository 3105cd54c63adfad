#!/usr/bin/env bash
# Regenerates the shipped models from the .geo files here with gmsh (Debian package `gmsh`).
# Surfaces: STL for every model, OFF/OBJ/PLY copies for the readers' tests. Demo hex mesh:
# gmsh's all-hex subdivision of a sphere. Run from anywhere; writes into models/ and tests/data/.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
models=$here/..
data=$here/../../tests/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$data"
for m in cube sphere torus lbracket plate; do
  gmsh -2 "$here/$m.geo" -format stl -o "$models/$m.stl" -v 1
  gmsh -2 "$here/$m.geo" -format vtk -o "$tmp/$m.vtk" -v 1
done
python3 "$here/surface_convert.py" "$tmp/cube.vtk" "$models/cube.off"
python3 "$here/surface_convert.py" "$tmp/torus.vtk" "$models/torus.off"
gmsh -2 "$here/cube_quads.geo" -format vtk -o "$tmp/cube_quads.vtk" -v 1
python3 "$here/surface_convert.py" "$tmp/cube_quads.vtk" "$models/cube_quads.off"
python3 "$here/surface_convert.py" "$tmp/sphere.vtk" "$data/sphere.obj"
python3 "$here/surface_convert.py" "$tmp/sphere.vtk" "$data/sphere.ply"
gmsh -2 "$here/cube.geo" -format stl -bin -o "$data/cube_binary.stl" -v 1
gmsh -3 "$here/sphere_hex.geo" -format vtk -o "$models/sphere_hex.vtk" -v 1
python3 "$here/cad_cylinder.py" "$models/cad_cylinder.stl"
python3 "$here/dumbbell.py" "$models/dumbbell.stl"
gmsh -2 "$here/bracket_cad.geo" -format stl -o "$models/bracket_cad.stl" -v 1
gmsh -2 "$here/cone.geo" -format stl -o "$models/cone.stl" -v 1
gmsh -2 "$here/wedge.geo" -format stl -o "$models/wedge.stl" -v 1
gmsh -2 "$here/flange.geo" -format stl -bin -o "$models/flange.stl" -v 1
gmsh -2 "$here/cone_and_cube.geo" -format stl -o "$data/cone_and_cube.stl" -v 1
gmsh -2 "$here/../../tests/bench/cad_parts/lbracket_chamfer_0.5.geo" -format stl -bin -o "$data/lbracket_chamfered.stl" -v 1
gmsh -2 "$here/../../tests/bench/cad_parts/block_chamfer_0.8.geo" -format stl -bin -o "$data/block_chamfered_0.8.stl" -v 1
python3 "$here/noisy_blob.py" 6 0.004 "$data/noisy_blob.stl"
