// A 30 × 20 × 10 block with every edge filleted 2 (fillets deeper than a few layers). (tests/bench/unseen_parts.sh)
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 30,20,10};
f() = Abs(Boundary{ Volume{1}; });
e() = Unique(Abs(Boundary{ Surface{f()}; }));
Fillet{1}{e()}{2}
