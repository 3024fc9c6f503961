// Brazilian disc, D = 50 mm, loaded on two arcs of 2 x 6 degrees at the top and bottom. The
// loaded diameter is embedded in the mesh (element edges along it), as in the laboratory the
// split runs there: the crack elements on it face the tensile stress at the centre squarely.
// Regenerate the mesh: gmsh -2 -format msh41 brazilian_disc.geo -o brazilian_disc.msh
R = 0.025;
alpha = 6 * Pi / 180;
size = 1.4e-3;
Point(1) = {0, 0, 0, size};
Point(2) = {R * Sin(alpha), R * Cos(alpha), 0, size};
Point(3) = {0, R, 0, size};
Point(4) = {-R * Sin(alpha), R * Cos(alpha), 0, size};
Point(5) = {-R, 0, 0, size};
Point(6) = {-R * Sin(alpha), -R * Cos(alpha), 0, size};
Point(7) = {0, -R, 0, size};
Point(8) = {R * Sin(alpha), -R * Cos(alpha), 0, size};
Point(9) = {R, 0, 0, size};
Circle(1) = {2, 1, 3};  // top loading arc, two halves
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 6};
Circle(5) = {6, 1, 7};  // bottom loading arc, two halves
Circle(6) = {7, 1, 8};
Circle(7) = {8, 1, 9};
Circle(8) = {9, 1, 2};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7, 8};
Plane Surface(1) = {1};
Line(9) = {7, 1};
Line(10) = {1, 3};
Line{9, 10} In Surface{1};
Physical Surface("rock") = {1};
Physical Curve("top") = {1, 2};
Physical Curve("bottom") = {5, 6};
Physical Curve("rim") = {3, 4, 7, 8};
Mesh.Algorithm = 6;
Mesh.RandomSeed = 1;
