// A 20 mm cube intersected with a ball of radius 13.5: flat faces meeting a sphere in curved edges. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {-10,-10,-10, 20,20,20};
Sphere(2) = {0,0,0, 13.5};
BooleanIntersection(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
