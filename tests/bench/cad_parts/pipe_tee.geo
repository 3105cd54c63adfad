// A pipe tee: a Ø20 tube along x with a Ø14 branch, bores Ø12 and Ø8 (saddle-shaped junction curves). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {-30,0,0, 60,0,0, 10};
Cylinder(2) = {0,0,0, 0,0,25, 7};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {-31,0,0, 62,0,0, 6};
Cylinder(5) = {0,0,0, 0,0,26, 4};
BooleanDifference(6) = { Volume{3}; Delete; }{ Volume{4,5}; Delete; };
