// An 80 × 50 × 8 plate with a 6 mm rib 25 high along it and two Ø6 holes. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 80,50,8};
Box(2) = {0,22,8, 80,6,25};
BooleanUnion(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {10,10,-1, 0,0,10, 3};
Cylinder(5) = {70,40,-1, 0,0,10, 3};
BooleanDifference(6) = {Volume{3}; Delete;}{Volume{4:5}; Delete;};
