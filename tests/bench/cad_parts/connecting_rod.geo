// A connecting rod: rings Ø20 and Ø14 (bores Ø12 and Ø8) 60 apart joined by a 6 × 4 web. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {0,0,0, 0,0,8, 10};
Cylinder(2) = {60,0,0, 0,0,8, 7};
Box(3) = {0,-3,2, 60,6,4};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
Cylinder(5) = {0,0,-1, 0,0,10, 6};
Cylinder(6) = {60,0,-1, 0,0,10, 4};
BooleanDifference(7) = { Volume{4}; Delete; }{ Volume{5,6}; Delete; };
