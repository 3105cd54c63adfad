// L-shaped bracket 20 × 20 × 6 mm with a 12 × 12 notch: one concave sharp edge.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 20, 20, 6};
Box(2) = {8, 8, -1, 13, 13, 8};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Mesh.MeshSizeMax = 1.5;
