// A blade 40 long, 4 thick, 20 high whose front is a 25° knife edge 9 long (an acute edge: the first layer cannot follow it). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Point(1) = {0,0,0}; Point(2) = {40,0,0}; Point(3) = {40,4,0}; Point(4) = {0,4,0}; Point(5)={-9,2,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4)={4,5}; Line(5)={5,1};
Curve Loop(1) = {1,2,3,4,5}; Plane Surface(1) = {1};
Extrude {0,0,20} { Surface{1}; }
