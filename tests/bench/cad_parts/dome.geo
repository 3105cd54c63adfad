// A hemispherical shell, outer radius 20, 1.5 thick, with a Ø6 hole at its top. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Sphere(1) = {0,0,0, 20};
Sphere(2) = {0,0,0, 18.5};
Box(3) = {-30,-30,-30, 60,60,30};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2,3}; Delete; };
Cylinder(5) = {0,0,10, 0,0,20, 3};
BooleanDifference(6) = { Volume{4}; Delete; }{ Volume{5}; Delete; };
