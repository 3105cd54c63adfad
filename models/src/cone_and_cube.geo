// Two bodies far apart: the Ø0.6-tipped cone of cone.geo and a 2 mm cube 150 mm away. The
// bounding box makes the default size (1/60 of its diagonal) too coarse for the cone's tip,
// which is what `plaster mesh` without --size must recover from (tests/data).
SetFactory("OpenCASCADE");
Cone(1) = {0, 0, 0, 0, 0, 10, 4, 0.3};
Box(2) = {150, -1, 0, 2, 2, 2};
Mesh.MeshSizeMax = 0.6;
