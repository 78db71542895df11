// The 200 x 60 x 3 mm plate of the examples as a Gmsh mesh (mm): 20 x 6 quadrangles on the same
// grid as the built-in plate, edge x = 0 named "root". Regenerate with
//   gmsh -2 plate_20x6.geo -format msh41 -o plate_20x6.msh
Point(1) = {0, 0, 0}; Point(2) = {200, 0, 0}; Point(3) = {200, 60, 0}; Point(4) = {0, 60, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = 21; Transfinite Curve{2, 4} = 7;
Transfinite Surface{1};
Recombine Surface{1};
Physical Surface("plate") = {1};
Physical Curve("root") = {4};
Physical Point("corner") = {3};
