// A twisted, tapered cantilever blade as a mid-surface, in mm: span along x from the root (x = 0)
// to the tip (x = 150), chord centred on the pitch axis (the x axis), 40 mm at the root tapering
// to 24 mm at the tip, twisted linearly by 20 degrees about the pitch axis from root to tip.
// Two transfinite patches (leading and trailing half) share the mid-chord line, so that the tip's
// mid-chord point is a mesh node: 30 x (4 + 4) quadrangles.
// Physical groups: "blade" (the shell surface), "root" (the clamped edge), "tip" (the tip's
// mid-chord point, where the blade is driven and its response measured).
// make_mesh.sh writes blade.msh (Gmsh 4.1) and blade.bdf (Nastran bulk data) from this file.
span = 150; c_root = 40; c_tip = 24; twist = 20 * Pi / 180;
n_stations = 7;
For i In {0 : n_stations - 1}
  s = i / (n_stations - 1);
  x = s * span;
  c = c_root + (c_tip - c_root) * s;
  a = twist * s;
  // Leading edge (y > 0 before twisting), mid-chord, trailing edge.
  Point(100 + i) = {x, 0.5 * c * Cos(a), 0.5 * c * Sin(a)};
  Point(200 + i) = {x, 0, 0};
  Point(300 + i) = {x, -0.5 * c * Cos(a), -0.5 * c * Sin(a)};
EndFor
Spline(1) = {100 : 100 + n_stations - 1};  // leading edge
Spline(2) = {200 : 200 + n_stations - 1};  // mid-chord (pitch axis: straight)
Spline(3) = {300 : 300 + n_stations - 1};  // trailing edge
last = n_stations - 1;
Line(4) = {200, 100};                // root, leading half
Line(5) = {300, 200};                // root, trailing half
Line(6) = {200 + last, 100 + last};  // tip, leading half
Line(7) = {300 + last, 200 + last};  // tip, trailing half
Curve Loop(1) = {2, 6, -1, -4};
Surface(1) = {1};
Curve Loop(2) = {3, 7, -2, -5};
Surface(2) = {2};
Transfinite Curve{1, 2, 3} = 61;
Transfinite Curve{4, 5, 6, 7} = 9;
Transfinite Surface{1, 2};
Recombine Surface{1, 2};
Physical Surface("blade") = {1, 2};
Physical Curve("root") = {4, 5};
Physical Point("tip") = {200 + last};
