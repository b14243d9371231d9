// The fixed portal of the box-in-box machine (models/BoxInBox/README.md): a steel window frame in
// the XY plane, 1.8 m x 1.8 m, bars 0.25 m wide and 0.8 m deep (z = -0.4 .. 0.4: deep enough that
// the vertical Y motor forces, acting in front of it, do not rock it out of its plane below
// 30 Hz). Pads of 80 x 80 mm on its front face carry the X rails (three track nodes per rail at
// x = -0.6, 0, 0.6 on the top and bottom bars); two feet under the bottom bar, 0.2 m x 0.6 m
// levelling plates, stand on the foundation.
SetFactory("OpenCASCADE");
W = 1.8; H = 1.8; b = 0.25; D = 0.4; Dp = 0.8; p = 0.08; fx = 0.2; fz = 0.6; t = 0.01; e = 1e-4;
Box(1) = {-W/2, -H/2, D - Dp, W, H, Dp};
Box(2) = {-W/2 + b, -H/2 + b, D - Dp - 0.1, W - 2*b, H - 2*b, Dp + 0.2};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
yTop = H/2 - b/2; yBottom = -H/2 + b/2;
For k In {0:2}
  x = -0.6 + 0.6*k;
  Box(10 + k) = {x - p/2, yTop - p/2, D, p, p, t};
  Box(20 + k) = {x - p/2, yBottom - p/2, D, p, p, t};
EndFor
zFoot = D - Dp/2;
Box(30) = {-0.7 - fx/2, -H/2 - t, zFoot - fz/2, fx, t, fz};
Box(31) = { 0.7 - fx/2, -H/2 - t, zFoot - fz/2, fx, t, fz};
BooleanUnion(40) = { Volume{3}; Delete; }{ Volume{10, 11, 12, 20, 21, 22, 30, 31}; Delete; };
For k In {0:2}
  x = -0.6 + 0.6*k;
  Physical Surface(Sprintf("top%g", k + 1)) = Surface In BoundingBox{x - p/2 - e, yTop - p/2 - e, D + t - e, x + p/2 + e, yTop + p/2 + e, D + t + e};
  Physical Surface(Sprintf("bottom%g", k + 1)) = Surface In BoundingBox{x - p/2 - e, yBottom - p/2 - e, D + t - e, x + p/2 + e, yBottom + p/2 + e, D + t + e};
EndFor
Physical Surface("footLeft") = Surface In BoundingBox{-0.7 - fx/2 - e, -H/2 - t - e, zFoot - fz/2 - e, -0.7 + fx/2 + e, -H/2 - t + e, zFoot + fz/2 + e};
Physical Surface("footRight") = Surface In BoundingBox{0.7 - fx/2 - e, -H/2 - t - e, zFoot - fz/2 - e, 0.7 + fx/2 + e, -H/2 - t + e, zFoot + fz/2 + e};
Physical Volume("body") = {40};
Mesh.CharacteristicLengthMax = 0.1;
Mesh.ElementOrder = 2;
