#pragma once
// How far a surface rendering's hits lie from a field's true surface
// {f = iso}, with the measures the mesh rows of `isomesh bench` use: each hit
// pixel's point ray.at(depth) is measured by distance_to_surface (the field's
// exact distance where it has one, else the local closest-point search), and
// its rendered normal against the field's outward normal (−∇f/|∇f|) at the
// nearest surface point. And which pixels should have been hit at all: the
// true first hit of each pixel's ray (reference_hits).
#include "isomesh/field/field.h"
#include "isomesh/render/camera.h"
#include "isomesh/render/surface_images.h"

#include <cstddef>
#include <cstdint>

namespace isomesh {

using HitMask = Image<std::uint8_t>;  // 1 where the pixel's ray meets the surface

// Whether each pixel's ray of `camera` meets {f = iso} inside field.bounds().
// Fields with an exact distance (sphere, torus, ...) are sphere-traced on it
// (steps of the distance, a hit below 1e-9 of the bounds' diagonal), which
// misses no crossing; the others are marched by first_iso_crossing at
// `fine_step` (world units), a fine-step reference rather than a closed form.
// Parallel over rows; the same mask whatever the thread count.
HitMask reference_hits(const Field& field, double iso, const Camera& camera, double fine_step);

struct HitAccuracy {
  std::size_t pixels = 0;          // in the image
  std::size_t hits = 0;            // pixels the rendering hit
  std::size_t reference_hits = 0;  // pixels the reference hit (0 without one)
  std::size_t disagreements = 0;   // pixels hit by exactly one of the two
  double mean_distance = 0.0;        // over the rendering's hits, each pixel alike
  double max_distance = 0.0;
  double mean_normal_degrees = 0.0;  // over the hits with a normal and a field gradient

  // Disagreements as a share of the pixels either covers (0 when neither does).
  double disagreement_fraction() const;
};

// `images` and `reference` (optional: nullptr) must have the camera's size.
// Deterministic whatever the thread count.
HitAccuracy measure_hit_accuracy(const SurfaceImages& images, const Camera& camera, const Field& truth, double iso,
                                 const HitMask* reference = nullptr);

}  // namespace isomesh
