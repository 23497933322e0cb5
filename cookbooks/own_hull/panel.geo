// A hull panel as a shell model (cookbook own_hull): a flat side shell,
// 2 m high, over a bilge of radius 1 m, 3 m long between two frames (y),
// with three longitudinal flat-bar stiffeners (0.2 m high) welded inboard
// at z = 0.5, 1.0, 1.5 m; meshed in 0.1 m quadrilaterals on the plates'
// mid-surfaces. Three parts (physical surfaces, their thicknesses in
// own_hull.prm) and the supported edges (a physical curve). x points
// inboard; the panel's outer face is the plane x = 0 above the bilge.
// All curves are extruded in one command, so that the side shell and the
// stiffeners share the nodes of the joint lines (T-joints).
//   gmsh -2 panel.geo -format msh22 -o panel.msh
L = 3;    // between frames [m]
H = 2;    // flat side shell [m]
R = 1;    // bilge radius [m]
d = 0.2;  // stiffener height [m]
h = 0.1;  // element size [m]

// The side shell's section at y = -L/2, split at the stiffeners.
Point(1) = {0, -L/2, H};
Point(2) = {0, -L/2, 1.5};
Point(3) = {0, -L/2, 1.0};
Point(4) = {0, -L/2, 0.5};
Point(5) = {0, -L/2, 0};
Point(6) = {R, -L/2, -R};
Point(7) = {R, -L/2, 0};   // centre of the bilge
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 5};
Circle(5) = {5, 7, 6};
// The stiffeners' sections, from the shell inboard.
Point(8) = {d, -L/2, 1.5};
Point(9) = {d, -L/2, 1.0};
Point(10) = {d, -L/2, 0.5};
Line(6) = {2, 8};
Line(7) = {3, 9};
Line(8) = {4, 10};
Transfinite Curve{1, 2, 3, 4} = 0.5/h + 1;
Transfinite Curve{5} = Ceil(Pi*R/2/h) + 1;
Transfinite Curve{6, 7, 8} = d/h + 1;

panel[] = Extrude {0, L, 0} { Curve{1, 2, 3, 4, 5, 6, 7, 8}; Layers{L/h}; Recombine; };
// For each curve: [top curve, surface, side curves...], 4 entries each.
Physical Surface("side shell", 1) = {panel[1], panel[5], panel[9], panel[13]};
Physical Surface("bilge strake", 2) = {panel[17]};
Physical Surface("stiffeners", 3) = {panel[21], panel[25], panel[29]};
// The plates' edges at the frames (y = +-L/2), the top and the bilge's
// lower end: simply supported in own_hull.prm. (Lines between plates are
// tagged too; no free edge, they make no boundary face.)
Physical Curve("supported edges", 5) = {1, 2, 3, 4, 5, 6, 7, 8, panel[0], panel[4], panel[8], panel[12],
                                        panel[16], panel[20], panel[24], panel[28], panel[2], panel[19]};
