// A 30 × 30 × 6 plate with a Ø5 hole countersunk to Ø11 (a 90° cone meeting the bore). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {-15,-15,0, 30,30,6};
Cylinder(2) = {0,0,-1, 0,0,8, 2.5};
Cone(3) = {0,0,3, 0,0,3.01, 2.5, 5.5};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
