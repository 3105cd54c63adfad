// A triangular prism whose long edge has a 15° dihedral angle (a sharp wedge, well under 90°).
// gmsh's STL export orients its faces inconsistently, as many CAD exports do.
SetFactory("OpenCASCADE");
Point(1) = {0, 0, 0};
Point(2) = {20, 0, 0};
Point(3) = {20, 5.36, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
Extrude {0, 0, 10} { Surface{1}; }
Mesh.MeshSizeMax = 1.0;
