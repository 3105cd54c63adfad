// Test helpers: solids the way CAD exports draw them, each flat facet as few long triangles.
#pragma once

#include "mesher/core/surface_mesh.h"

#include <Eigen/Core>

#include <vector>

namespace plaster::test {

/// A closed, outward-oriented prism from z = 0 to `length` over `section`, a polygon in the xy
/// plane counter-clockwise and star-shaped around its vertices' mean: one facet of two triangles
/// per polygon edge, spanning the whole length, and the caps as fans around that mean.
SurfaceMesh extruded_polygon(const std::vector<Eigen::Vector2d>& section, double length);

/// A closed, outward-oriented cylinder on the z axis from 0 to `length`: `sides` side facets of
/// two triangles each, spanning the whole length, and the caps as fans around their centres.
SurfaceMesh faceted_cylinder(double radius, double length, int sides = 48);

/// A closed, outward-oriented box [0, x] × [0, y] × [0, z] of 12 triangles, two per face.
SurfaceMesh faceted_box(double x, double y, double z);

/// A closed, outward-oriented box [0, x] × [0, y] × [0, z] with every edge chamfered by `c`
/// (45°, legs c) and every corner cut by the triangle where three chamfers meet: 26 flat
/// polygons (6 faces, 12 chamfers, 8 corner triangles), as a CAD export of a machined block.
SurfaceMesh chamfered_box(double x, double y, double z, double c);

/// A closed, outward-oriented cube [0, side]³ with a square boss `width` wide and `height` high
/// centred on its top face: 28 triangles, the top face an annulus of 8 around the boss's foot.
SurfaceMesh cube_with_boss(double side, double width, double height);

/// A closed, outward-oriented regular tetrahedron of edge 2√2: vertices (1, 1, 1), (1, −1, −1),
/// (−1, 1, −1), (−1, −1, 1), one triangle per face.
SurfaceMesh regular_tetrahedron();

/// The same surface with every face reversed (as some exporters write a part).
SurfaceMesh turned_inside_out(const SurfaceMesh& surface);

}  // namespace plaster::test
