// A U channel 60 long, 20 wide, 15 high, walls and web 3 thick. (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 60,20,15};
Box(2) = {-1,3,3, 62,14,13};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
