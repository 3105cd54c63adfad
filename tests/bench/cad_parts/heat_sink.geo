// A heat sink: a 40 × 30 × 4 base with six fins 1.5 thick and 15 high (thin walls, narrow gaps). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 40,30,4};
For i In {0:5}
  Box(10+i) = {2+i*6.8,0,4, 1.5,30,15};
EndFor
BooleanUnion(100) = { Volume{1}; Delete; }{ Volume{10:15}; Delete; };
