#pragma once
// Hierarchical radiosity (Hanrahan, Salzman & Aupperle 1991): light travels along links
// between nodes of the elements' quadtrees (hierarchy.h), each link at the coarsest pair of
// levels whose transport is accurate enough, so that the number of links, and with it the cost
// of a solve, grows about linearly with the elements instead of with their square.
//
// Linking (refine), for a receiver node r and a source node s, with B and H the radiosity and
// irradiance of the last solve:
//  * nodes that straddle each other's planes are split first (only part of one sees the other);
//  * the unoccluded form factor from points of r to the polygon s (point_to_polygon: exact for
//    a point), at the three points of the quadrature rule exact for quadratics and at the
//    centroid; their spread bounds how much of B_s F using one value for all of r gets wrong;
//  * using s's mean radiosity gets F (B_max - B_min) wrong, over s's children;
//  * the larger of the two, against `link_tolerance` times r's own irradiance (relative, so a
//    dim wall is as exact as a lit one), decides: above, split r or s (the one whose error is
//    larger, else whichever is not a leaf) and link their children; below, link, with the
//    visibility of `visibility_rays` rays between random points of r and s, each weighted by
//    the kernel cos cos / d^2 between its ends. A partly visible link whose light matters
//    (B_s F above the allowance) is split further: that refines shadow boundaries. A link
//    ends at its source's four children, each with its own factor, so the gather sees B's
//    variation over the source to first order.
//  * Points inside closed meshes (the floor under a block) are no part of a receiver: their
//    rays are left out of its visibility, and its exposed area (exposed_areas) weighs its
//    children's radiosity, so that B is the radiosity of what can be seen.
// Linking runs from the roots again after each solve with the new B and H: first 10 times
// coarser from a uniform guess, then at the tolerance until the number of links settles.
//
// Solving: Jacobi sweeps of gather (each node's irradiance from its links, F V B_s) and
// push-pull (irradiance pushed down the tree and summed, radiosity B = E + rho H at the leaves,
// pulled up as exposed-area-weighted means), until the radiosity's change in a sweep, summed as
// power over the elements, is below `convergence` times the emitted power.
//
// At the top, each source triangle's quadtree is linked as a receiver against a tree of
// clusters of source triangles (clusters.h, linking.h): a far cluster whose light is small or
// uniform enough sends it through one link, with its mean radiosity and a projected area
// that knows which way its members face; a near one is split down to its triangles. So
// linking costs about n log n in the number n of source triangles, not n^2.

#include <cstddef>

#include "radiant/render/radiosity/solver.h"

namespace radiant::radiosity {

// The solution on `elements` (made with MeshingOptions::power_of_two, not refined since).
Solution solve_hierarchical(const Elements& elements, const SolveOptions& options);

}  // namespace radiant::radiosity
