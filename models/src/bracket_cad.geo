// CAD-style tessellation of a bracket: 30 × 20 × 8 mm block with a notch and a Ø8 through hole,
// meshed as coarsely as gmsh allows (long slivers, like an STL export from CAD).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 30, 20, 8};
Box(2) = {18, -1, 4, 13, 22, 5};
Cylinder(3) = {9, 10, -1, 0, 0, 10, 4};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
Mesh.MeshSizeMin = 100;
Mesh.MeshSizeMax = 100;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MinimumCirclePoints = 40;
Mesh.MinimumCurvePoints = 2;
