// Drawing far from the origin. A vertex is drawn from floats: at 4,100 km
// (a UTM northing in centimetres) a float is exact only to 32 cm, and the
// eye's offset folded into the modelview matrix cancels it in float again,
// so measured terrain in its own coordinates was drawn torn apart, through
// the robot standing on it. OSG composes its matrices in double: geometry
// whose vertices are small beside a transform that holds the large offset
// is drawn as exactly as near the origin. These put it so.
#pragma once

#include <osg/Node>

#include <cstddef>

namespace gdl::viewer {

// Moves the vertices of each Geode (and each drawable outside one) whose
// bounding-box centre is off the grid point at the origin by its grid
// point (gdl::grid_point, gdl/scene_geometry.hpp), and hangs it under a MatrixTransform translating it back: the same
// picture, from small numbers. Object-linear texture generation in the
// geode's own state is moved with it. A geode that shares a geometry with
// another, or inherits object-linear generation from above, is left as it
// is. Returns how many were moved; geometry within grid/2 of the origin
// (every model in this repository, at a grid of 100 m) is never touched.
std::size_t recentre_far_geometry(osg::Node& root, double grid);

}  // namespace gdl::viewer
