// A 100 x 50 mm plate meshed in triangles (mm), for the triangle path of the Gmsh reader.
Point(1) = {0, 0, 0, 25}; Point(2) = {100, 0, 0, 25}; Point(3) = {100, 50, 0, 25}; Point(4) = {0, 50, 0, 25};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Surface("plate") = {1};
Physical Curve("left") = {4};
