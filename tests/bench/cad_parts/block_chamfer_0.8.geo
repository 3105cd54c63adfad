// A 50 × 30 × 12 block, every edge chamfered 0.8, two Ø8 holes. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 50,30,12};
f() = Abs(Boundary{Volume{1};});
e() = Unique(Abs(Boundary{Surface{f()};}));
Chamfer{1}{e()}{f(0),f(0),f(0),f(0),f(1),f(1),f(1),f(1),f(2),f(2),f(2),f(2)}{0.8}
Cylinder(3) = {12,15,-1, 0,0,14, 4};
Cylinder(4) = {38,15,-1, 0,0,14, 4};
BooleanDifference(5) = {Volume{1}; Delete;}{Volume{3:4}; Delete;};
