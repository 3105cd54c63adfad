// An open box 40 × 30 × 20 with walls and floor 3 thick (walls thinner than the default size). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 40,30,20};
Box(2) = {3,3,3, 34,24,20};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
