// A 0.2 m x 0.02 m x 0.02 m steel cantilever of 20 x 2 x 2 hexahedra; the faces at x = 0 and
// x = L are the physical surfaces "root" and "tip" (the retained nodes' node sets).
L = 0.2; a = 0.02; n = 20; m = 2;
Point(1) = {0, 0, 0}; Point(2) = {0, a, 0}; Point(3) = {0, a, a}; Point(4) = {0, 0, a};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = m + 1; Transfinite Surface{1}; Recombine Surface{1};
out[] = Extrude {L, 0, 0} { Surface{1}; Layers{n}; Recombine; };
Physical Surface("root") = {1};
Physical Surface("tip") = {out[0]};
Physical Volume("body") = {out[1]};
