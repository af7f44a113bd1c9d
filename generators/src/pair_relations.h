#pragma once
// The builders of the pair generator's relations (pair_dataset.h): each draws one (a, b) pair of
// the odd class of a directed relation (or of a symmetric one, 5 and 6) from the Rng, in the
// scene frame with the floor at z = 0, and checks the invariant that makes its label true.
#include "seeded_random.h"

#include <pcl/ibs/scene.h>

#include <pcl/PolygonMesh.h>

namespace pcl {
namespace ibs {
namespace pair_generator {

struct Pair {
  pcl::PolygonMesh a, b;
};

/** \throws std::logic_error naming the invariant if ok is false (a generator bug, not bad luck:
 * every construction leaves room for its check). */
void require(bool ok, const char* what);

/** The scene of a pair: objects "a" (label 1) and "b" (label 2) holding copies of the meshes. */
Scene makeScene(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b);

/** Place b beside a at horizontal clearance `gap` (between their circumscribed vertical
 * cylinders about the centroids) in a random direction, both on the floor. */
Pair besideEachOther(Rng& r, pcl::PolygonMesh a, pcl::PolygonMesh b, float gap);

// Complex relations (complex_relations.cpp): the IBS has a non-zero Betti number.
Pair enclosedBy(Rng& r);  ///< class 1: a inside a closed container b
Pair encircledBy(Rng& r); ///< class 3: a pole a through a ring b
Pair interlocked(Rng& r); ///< class 5: two tori linked like chain links

// Simple relations (simple_relations.cpp).
Pair sideBySideSimilar(Rng& r); ///< class 6: beside each other, similar heights
Pair tuckedUnder(Rng& r);       ///< class 7: a under the top of table b, between its legs
Pair sideBySideHigher(Rng& r);  ///< class 9: a beside b and 1.7-3 times as high
Pair looselyAbove(Rng& r);      ///< class 11: a floating well above b
Pair onTopOf(Rng& r);           ///< class 13: a resting on b's flat top
Pair partiallyInside(Rng& r);   ///< class 15: a stick a standing in an open container b

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
