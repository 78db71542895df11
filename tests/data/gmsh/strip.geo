// A 200 x 60 mm strip in the x-y plane (mm), 4 x 2 quadrangles, with a stiffener line along
// y = 60 (a beam), a clamped edge x = 0 and a tip point. Regenerate the meshes with
//   gmsh -2 strip.geo -format msh41 -o strip.msh
//   gmsh -2 strip.geo -format msh41 -bin -o strip_bin.msh
L = 200; W = 60;
Point(1) = {0, 0, 0}; Point(2) = {L, 0, 0}; Point(3) = {L, W, 0}; Point(4) = {0, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = 5; Transfinite Curve{2, 4} = 3;
Transfinite Surface{1};
Recombine Surface{1};
Physical Surface("skin") = {1};
Physical Curve("root") = {4};
Physical Curve("stiffener") = {3};
Physical Point("tip") = {3};
Physical Curve(7) = {2};
