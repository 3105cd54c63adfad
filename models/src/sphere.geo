// Sphere of radius 5 mm.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 5};
Mesh.MeshSizeMax = 1.0;
