// A hexagon nut 20 across corners, 8 high, a Ø10 bore, both ends chamfered at 30° by cones. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
r = 10;
For i In {0:5}
  Point(i+1) = {r*Cos(i*Pi/3), r*Sin(i*Pi/3), 0};
EndFor
For i In {0:5}
  Line(i+1) = {i+1, (i+1)%6+1};
EndFor
Curve Loop(1) = {1:6};
Plane Surface(1) = {1};
Extrude {0,0,8} { Surface{1}; }
Cylinder(10) = {0,0,-1, 0,0,10, 5};
BooleanDifference(11) = { Volume{1}; Delete; }{ Volume{10}; Delete; };
Cone(12) = {0,0,-0.01, 0,0,8.02, 12.5, 12.5-8.02*0.3};
Cone(13) = {0,0,8.01, 0,0,-8.02, 12.5, 12.5-8.02*0.3};
BooleanIntersection(14) = { Volume{11}; Delete; }{ Volume{12}; Delete; };
BooleanIntersection(15) = { Volume{14}; Delete; }{ Volume{13}; Delete; };
