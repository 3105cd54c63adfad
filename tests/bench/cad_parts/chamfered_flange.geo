// A Ø60 flange with a Ø24 hub, a Ø14 bore, four Ø6 bolt holes and one chamfered edge. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {0,0,0, 0,0,10, 30};
Cylinder(2) = {0,0,10, 0,0,20, 12};
BooleanUnion(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Cylinder(4) = {0,0,-1, 0,0,40, 7};
Cylinder(5) = {22,0,-1, 0,0,12, 3};
Cylinder(6) = {-22,0,-1, 0,0,12, 3};
Cylinder(7) = {0,22,-1, 0,0,12, 3};
Cylinder(8) = {0,-22,-1, 0,0,12, 3};
BooleanDifference(9) = {Volume{3}; Delete;}{Volume{4:8}; Delete;};
f() = Abs(Boundary{Volume{9};});
e() = Unique(Abs(Boundary{Surface{f()};}));
Chamfer{9}{e(0)}{f(0)}{1.0}
