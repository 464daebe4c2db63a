#pragma once
// A pinhole camera: look-at, vertical field of view, image size. Rays go
// through pixel centres; pixel (0, 0) is the top-left one. Depth images hold
// the distance along each (unit) ray, in world units.
#include "isomesh/core/vec.h"

namespace isomesh {

struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, -1.0};  // unit length
  Vec3 at(double t) const { return origin + t * direction; }
};

struct Camera {
  Vec3 eye{0.0, 0.0, 3.0};
  Vec3 target{0.0};
  Vec3 up{0.0, 1.0, 0.0};
  double fov_y_degrees = 35.0;
  int width = 512;
  int height = 512;

  // The ray through image point (x, y) in pixels: (px + 0.5, py + 0.5) is the
  // centre of pixel (px, py).
  Ray ray(double x, double y) const;
  Ray pixel_ray(int px, int py) const { return ray(px + 0.5, py + 0.5); }
  // Unit direction the camera looks along.
  Vec3 forward() const;
  // Throws InputError if eye == target, up is parallel to the view, the
  // field of view is not in (0, 180) or the size is not positive.
  void validate() const;
};

// A camera that sees all of `bounds` from the direction `from` (eye minus
// target, any length), with the box's bounding sphere just inside the
// narrower of the two fields of view plus a 5% margin.
Camera frame_bounds(const Box3& bounds, int width, int height, const Vec3& from = Vec3(1.0, 0.8, 1.6),
                    double fov_y_degrees = 35.0);

// The parameter interval [t0, t1] where the ray lies inside the box, clipped
// to t >= 0; false if it misses (slab method).
bool clip_ray(const Ray& ray, const Box3& box, double& t0, double& t1);

}  // namespace isomesh
