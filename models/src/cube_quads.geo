// 10 mm cube with a quad surface mesh (for the quad OFF reader path).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 10, 10, 10};
Mesh.MeshSizeMax = 2.0;
Mesh.RecombineAll = 1;
