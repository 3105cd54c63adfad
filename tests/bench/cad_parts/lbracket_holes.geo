// An L-bracket 60 × 40 × 40, 6 thick, four Ø5 bolt holes and a Ø8 cross hole. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 60,40,6};
Box(2) = {0,0,0, 6,40,40};
BooleanUnion(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {20,10,-1, 0,0,8, 2.5};
Cylinder(5) = {45,10,-1, 0,0,8, 2.5};
Cylinder(6) = {20,30,-1, 0,0,8, 2.5};
Cylinder(7) = {45,30,-1, 0,0,8, 2.5};
Cylinder(8) = {-1,20,25, 8,0,0, 4};
BooleanDifference(9) = {Volume{3}; Delete;}{Volume{4:8}; Delete;};
