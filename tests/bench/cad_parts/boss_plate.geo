// A 40 × 40 × 5 plate with a Ø12 boss 10 high (a circular concave edge). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {-20,-20,0, 40,40,5};
Cylinder(2) = {0,0,5, 0,0,10, 6};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
