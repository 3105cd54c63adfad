// A 40 × 40 × 5 plate with nine Ø1 through holes (holes far below the default size). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 40,40,5};
k = 0;
For i In {0:2}
 For j In {0:2}
  Cylinder(10+k) = {10+10*i,10+10*j,-1, 0,0,7, 0.5};
  k = k+1;
 EndFor
EndFor
BooleanDifference(100) = { Volume{1}; Delete; }{ Volume{10:18}; Delete; };
