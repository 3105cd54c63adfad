// A cup Ø30 × 30, wall 2 and bottom 3 thick. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {0,0,0, 0,0,30, 15};
Cylinder(2) = {0,0,3, 0,0,30, 13};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
