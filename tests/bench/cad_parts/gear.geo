// A spur-gear blank: a Ø40 × 8 disc with 14 teeth 5 wide standing 4 proud and a Ø12 bore (sharp concave tooth roots). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Cylinder(1) = {0,0,0, 0,0,8, 20};
n = 14;
For i In {0:n-1}
  Box(10+i) = {19,-2.5,0, 5,5,8};
  Rotate {{0,0,1},{0,0,0}, 2*Pi*i/n} { Volume{10+i}; }
EndFor
BooleanUnion(100) = { Volume{1}; Delete; }{ Volume{10:10+n-1}; Delete; };
Cylinder(200) = {0,0,-1, 0,0,10, 6};
BooleanDifference(300) = { Volume{100}; Delete; }{ Volume{200}; Delete; };
