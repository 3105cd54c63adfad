// A stepped shaft Ø16 / Ø10 / Ø7, 60 long, with a round groove (r 1) on its middle step. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {0,0,0, 0,0,20, 8};
Cylinder(2) = {0,0,20, 0,0,30, 5};
Cylinder(3) = {0,0,50, 0,0,10, 3.5};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
Torus(5) = {0,0,35, 5, 1};
BooleanDifference(6) = { Volume{4}; Delete; }{ Volume{5}; Delete; };
