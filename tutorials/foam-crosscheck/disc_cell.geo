// Unit cell of a square array of discs: a square of side l with a centred disc at solid fraction c
// (c = pi r^2 / l^2). Periodic in x and y. Physical groups, as foamTools/README.md expects them:
//   fluid                        the pore space (surface)
//   walls                        the grain boundary (curves)
//   left/right, bottom/top       the periodic pairs, declared periodic so that their nodes match
// Parameters (gmsh -setnumber NAME VALUE, or geoToFoam --setnumber NAME VALUE):
//   l  cell side [m], c  solid fraction, n  cells along a side (the disc gets cells half that size).
SetFactory("OpenCASCADE");
DefineConstant[ l = 1e-3, c = 0.2, n = 30 ];
r = l * Sqrt(c / Pi);
Rectangle(1) = {0, 0, 0, l, l};
Disk(2) = {l / 2, l / 2, 0, r};
BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };

// Curves found by position after the Boolean operation; OpenCASCADE pads bounding boxes, hence e.
e = l * 1e-3;
left()   = Curve In BoundingBox{-e, -e, -e, e, l + e, e};
right()  = Curve In BoundingBox{l - e, -e, -e, l + e, l + e, e};
bottom() = Curve In BoundingBox{-e, -e, -e, l + e, e, e};
top()    = Curve In BoundingBox{-e, l - e, -e, l + e, l + e, e};
grain()  = Curve In BoundingBox{l / 2 - r - e, l / 2 - r - e, -e, l / 2 + r + e, l / 2 + r + e, e};
Periodic Curve{right()} = {left()} Translate{l, 0, 0};
Periodic Curve{top()} = {bottom()} Translate{0, l, 0};

MeshSize{:} = l / n;
MeshSize{PointsOf{Curve{grain()};}} = l / (2 * n);

Physical Surface("fluid") = {3};
Physical Curve("walls") = {grain()};
Physical Curve("left") = {left()};
Physical Curve("right") = {right()};
Physical Curve("bottom") = {bottom()};
Physical Curve("top") = {top()};
