// An ice block of a user's shape (cookbook own_hull): a section with a
// rounded nose, 1.2 m wide (y), meshed in hexahedra of about 0.1 m (a
// transfinite section extruded in layers). The nose faces +x, towards the
// hull panel; the flat back face is the driven face.
//   gmsh -3 growler.geo -format msh22 -o growler.msh
x0 = -1.05;   // back face [m]
x1 = -0.35;   // where the nose begins [m]
xn = -0.05;   // tip of the nose [m]
z0 = -0.6; z1 = 1.0;
W = 1.2;

Point(1) = {x0, -W/2, z0};
Point(2) = {x1, -W/2, z0};
Point(3) = {xn, -W/2, (z0 + z1)/2 + 0.1};
Point(4) = {x1, -W/2, z1};
Point(5) = {x0, -W/2, z1};
Line(1) = {1, 2};
Spline(2) = {2, 3, 4};   // the nose
Line(3) = {4, 5};
Line(4) = {5, 1};        // the back
Transfinite Curve{1, 3} = 8;
Transfinite Curve{2, 4} = 17;
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Surface{1};
Recombine Surface{1};
block[] = Extrude {0, W, 0} { Surface{1}; Layers{12}; Recombine; };

Physical Volume("growler", 1) = {block[1]};
Physical Surface("back", 3) = {block[5]};
