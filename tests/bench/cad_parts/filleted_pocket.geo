// A 50 × 30 × 10 block, four of its edges filleted 3, a Ø12 hole and a slot across the top. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 50,30,10};
Fillet{1}{1,3,5,7}{3}
Cylinder(2) = {25,15,-1, 0,0,12, 6};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Box(4) = {10,-1,7, 30,32,4};
BooleanDifference(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};
