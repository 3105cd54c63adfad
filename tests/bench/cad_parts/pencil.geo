// A Ø8 rod 40 long with a conical point 12 long (a cone apex of 37°). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {0,0,0, 0,0,40, 4};
Cone(2) = {0,0,40, 0,0,12, 4, 0};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
