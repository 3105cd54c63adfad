// A Ø20 cylinder with a Ø10 branch fused on it (a saddle-shaped concave edge). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {-25,0,0, 50,0,0, 10};
Cylinder(2) = {0,0,0, 0,0,18, 5};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
