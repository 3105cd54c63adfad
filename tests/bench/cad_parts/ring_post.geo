// A torus ring (R 15, r 4) fused with a Ø6 post and a Ø5 cross bar through it (concave junctions of curved faces, no fillets). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Torus(1) = {0,0,0, 15, 4};
Cylinder(2) = {0,0,-4, 0,0,30, 3};
Cylinder(3) = {-15,0,0, 30,0,0, 2.5};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
