// A cone from a Ø8 base to a Ø0.6 top over 10 mm: a curve much tighter than the base's, with
// sharp rims, for meshing at sizes the tip barely resolves.
SetFactory("OpenCASCADE");
Cone(1) = {0, 0, 0, 0, 0, 10, 4, 0.3};
Mesh.MeshSizeMax = 0.6;
