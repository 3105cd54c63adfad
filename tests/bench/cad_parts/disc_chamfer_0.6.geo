// A Ø50 disc 8 thick with a Ø12 bore, its rims chamfered 0.6. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {0,0,0, 0,0,8, 25};
f() = Abs(Boundary{Volume{1};});
e() = Unique(Abs(Boundary{Surface{f()};}));
Chamfer{1}{e()}{f(0),f(0),f(0)}{0.6}
Cylinder(2) = {0,0,-1, 0,0,10, 6};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
