// 10 mm cube.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 10, 10, 10};
Mesh.MeshSizeMax = 1.5;
