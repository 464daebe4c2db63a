#pragma once
// Distance from a point to a field's surface {f = iso}: the reference that
// mesh accuracy is measured against.
#include "isomesh/field/field.h"

namespace isomesh {

// Newton projection along the gradient, q ← q − (f(q) − iso)·∇f/|∇f|², with
// steps limited to a tenth of the bounds' size and halved until |f − iso|
// shrinks. Returns the last iterate (a point on the surface when it
// converged; check f there if it matters).
Vec3 project_to_surface(const Field& field, double iso, const Vec3& p, int iterations = 50);

// The nearest surface point to p found locally: the Newton projection, then
// repeated steps along the tangent plane towards p, each projected back onto
// the surface, while the distance shrinks. For p near a smooth surface this
// is the nearest point.
Vec3 closest_surface_point(const Field& field, double iso, const Vec3& p, int iterations = 30);

// The distance from p to the surface {f = iso}: the field's exact distance
// where it has one (Field::exact_distance: for a negated SDF at iso 0 that is
// |value|; sphere, torus, box, the double torus away from its crease, and
// their translations, rotations and uniform scalings), else
// |p − closest_surface_point(p)|.
double distance_to_surface(const Field& field, double iso, const Vec3& p);

// The same distance, with the point to take the surface's normal at: the
// closest surface point when it was searched for, else p itself (an exact
// distance field's gradient at p is the normal of its nearest surface point).
struct SurfaceDistance {
  double distance;
  Vec3 normal_at;
};
SurfaceDistance surface_distance(const Field& field, double iso, const Vec3& p);

}  // namespace isomesh
