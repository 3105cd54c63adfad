// A 40 × 30 × 10 block, every edge filleted `edge`, a Ø10 hole. (tests/bench/unseen_parts.sh)
// edge: 0.3 0.6 1.0
DefineConstant[ edge = {0.3, Name "edge"} ];
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 40,30,10};
f() = Abs(Boundary{Volume{1};});
e() = Unique(Abs(Boundary{Surface{f()};}));
Fillet{1}{e()}{edge}
Cylinder(3) = {20,15,-1, 0,0,12, 5};
BooleanDifference(4) = {Volume{1}; Delete;}{Volume{3}; Delete;};
