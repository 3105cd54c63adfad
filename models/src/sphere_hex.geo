// Demo hex mesh: gmsh's all-hex subdivision (tets split into 4 hexes) of a unit sphere.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Mesh.MeshSizeMax = 0.25;
Mesh.SubdivisionAlgorithm = 2;
Physical Volume(1) = {1};
