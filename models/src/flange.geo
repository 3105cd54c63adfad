// A machined flange with every edge rounded (r 0.4): disc Ø24 × 4, hub Ø12 × 6, bore Ø6, four
// bolt holes Ø2.6 on a Ø18 circle. A CAD part whose blends are narrow strips of long triangles
// next to flat faces, tessellated at 1.2 as a CAD exporter would.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 1.2;
Mesh.MeshSizeMax = 1.2;
Cylinder(1) = {0, 0, 0, 0, 0, 4, 12};
Cylinder(2) = {0, 0, 4, 0, 0, 6, 6};
BooleanUnion(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {0, 0, -1, 0, 0, 12, 3};
For k In {0:3}
  Cylinder(5 + k) = {9 * Cos(k * Pi / 2 + Pi / 4), 9 * Sin(k * Pi / 2 + Pi / 4), -1, 0, 0, 6, 1.3};
EndFor
BooleanDifference(10) = {Volume{3}; Delete;}{Volume{4:8}; Delete;};
f() = Abs(Boundary{Volume{10};});
e() = Unique(Abs(Boundary{Surface{f()};}));
Fillet{10}{e()}{0.4}
