// Torus, major radius 5 mm, minor radius 2 mm (genus 1).
SetFactory("OpenCASCADE");
Torus(1) = {0, 0, 0, 5, 2};
Mesh.MeshSizeMax = 0.8;
