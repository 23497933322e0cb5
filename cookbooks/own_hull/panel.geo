// A hull panel as a shell model (cookbook own_hull): a flat side shell,
// 2 m high, over a bilge of radius 1 m, 3 m long between two frames (y),
// meshed in 0.1 m quadrilaterals on the plates' mid-surfaces. Two parts
// (physical surfaces, their thicknesses in own_hull.prm) and the supported
// edges (a physical curve). x points inboard; the panel's outer face is
// the plane x = 0 above the bilge.
//   gmsh -2 panel.geo -format msh22 -o panel.msh
L = 3;    // between frames [m]
H = 2;    // flat side shell [m]
R = 1;    // bilge radius [m]
h = 0.1;  // element size [m]

Point(1) = {0, -L/2, H};
Point(2) = {0, -L/2, 0};
Point(3) = {R, -L/2, -R};
Point(4) = {R, -L/2, 0};   // centre of the bilge
Line(1) = {1, 2};
Circle(2) = {2, 4, 3};
Transfinite Curve{1} = H/h + 1;
Transfinite Curve{2} = Ceil(Pi*R/2/h) + 1;

side[]  = Extrude {0, L, 0} { Curve{1}; Layers{L/h}; Recombine; };
bilge[] = Extrude {0, L, 0} { Curve{2}; Layers{L/h}; Recombine; };

Physical Surface("side shell", 1) = {side[1]};
Physical Surface("bilge strake", 2) = {bilge[1]};
// The edges at the frames (y = +-L/2), the top and the bilge's lower end:
// simply supported in own_hull.prm. (The line between the two plates is
// tagged too; it is no free edge, so it makes no boundary face.)
Physical Curve("supported edges", 5) = {1, 2, side[0], bilge[0], side[2], side[3], bilge[3]};
