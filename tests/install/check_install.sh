#!/bin/sh
# Installs the build tree into a scratch prefix, builds the example project against it with
# find_package(plaster), runs it on a model and checks the mesh it wrote with VTK's reader and
# vtkMeshQuality (independent of plaster). Usage: check_install.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -eu
build=$1 source=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
test -x "$scratch/prefix/bin/plaster"
cmake -S "$source/tests/install/example" -B "$scratch/example" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log"
cmake --build "$scratch/example" -j2 > "$scratch/build.log"
out=$("$scratch/example/mesh_example" "$source/models/cube.stl" "$scratch/cube.vtu" 3)
echo "example printed: $out"
/usr/bin/python3 -W ignore - "$scratch/cube.vtu" "$out" <<'PY'
import sys, vtk
path, printed = sys.argv[1], sys.argv[2].split()
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(path); r.Update()
g = r.GetOutput()
assert g.GetNumberOfCells() == int(printed[0]) > 100, (g.GetNumberOfCells(), printed)
assert all(g.GetCellType(c) == vtk.VTK_HEXAHEDRON for c in range(g.GetNumberOfCells()))
q = vtk.vtkMeshQuality(); q.SetInputData(g); q.SetHexQualityMeasureToScaledJacobian(); q.Update()
a = q.GetOutput().GetCellData().GetArray("Quality")
worst = min(a.GetValue(c) for c in range(a.GetNumberOfTuples()))
assert worst > 0 and abs(worst - float(printed[1])) < 1e-5, (worst, printed)
print("ok:", g.GetNumberOfCells(), "hexes, min scaled Jacobian", worst)
PY
