// An angle bracket 60 × 30 × 40, 6 thick, its bend filleted 3, a 20 × 8 slot with round ends. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 60,30,6};
Box(2) = {0,0,0, 6,30,40};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {25,15,-1, 0,0,8, 4};
Cylinder(5) = {45,15,-1, 0,0,8, 4};
Box(6) = {25,11,-1, 20,8,8};
BooleanDifference(7) = { Volume{3}; Delete; }{ Volume{4,5,6}; Delete; };
bend() = Curve In BoundingBox{5.9,-1,5.9, 6.1,31,6.1};
Fillet{7}{ bend() }{3}
