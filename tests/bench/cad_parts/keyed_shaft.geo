// A Ø12 shaft 50 long with a keyway 3 wide, 1.5 deep and 30 long. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {0,0,0, 50,0,0, 6};
Box(2) = {10,-1.5,4.5, 30,3,3};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
