// An L-bracket 60 × 40 × 40, 6 thick, every edge chamfered 0.5. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 60,40,6};
Box(2) = {0,0,0, 6,40,40};
BooleanUnion(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
f() = Abs(Boundary{Volume{3};});
e() = Unique(Abs(Boundary{Surface{f()};}));
Chamfer{3}{e()}{f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0),f(0)}{0.5}
