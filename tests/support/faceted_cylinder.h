// Test helper: a cylinder the way CAD exports draw it, every side facet two needles.
#pragma once

#include "mesher/core/surface_mesh.h"

namespace plaster::test {

/// A closed, outward-oriented cylinder on the z axis from 0 to `length`: `sides` side facets of
/// two triangles each, spanning the whole length, and the caps as fans around their centres.
SurfaceMesh faceted_cylinder(double radius, double length, int sides = 48);

}  // namespace plaster::test
