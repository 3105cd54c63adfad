// Thin plate 20 × 20 × 1.5 mm: thinner than two layers of the default size.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 20, 20, 1.5};
Mesh.MeshSizeMax = 1.5;
