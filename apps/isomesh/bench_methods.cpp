#include "bench_methods.h"

#include "report.h"

#include "isomesh/core/error.h"
#include "isomesh/mesh/surface_refinement.h"
#include "isomesh/mesher/method.h"
#include "cgal_peer.h"
#include "openvdb_peer.h"
#include "vtk_peer.h"

#include <stdexcept>

namespace isomesh::cli {
namespace {

class IsomeshRunner final : public BenchRunner {
 public:
  IsomeshRunner(const DenseVolume& v, MeshMethod m) : volume_(v), method_(m) {}
  std::size_t run(double iso) override {
    mesh_ = extract_isosurface(volume_, iso, method_);
    return mesh_.triangles.size();
  }
  IndexedMesh mesh() const override { return mesh_; }

 private:
  const DenseVolume& volume_;
  MeshMethod method_;
  IndexedMesh mesh_;
};

// mc, then every vertex moved onto the field's exact surface (--refine).
class RefinedRunner final : public BenchRunner {
 public:
  explicit RefinedRunner(const BenchInput& in) : in_(in) {}
  std::size_t run(double iso) override {
    mesh_ = extract_isosurface(in_.volume, iso, MeshMethod::mc);
    refine_to_surface(mesh_, *in_.scene.field, iso, {4, in_.voxel});
    return mesh_.triangles.size();
  }
  IndexedMesh mesh() const override { return mesh_; }

 private:
  BenchInput in_;
  IndexedMesh mesh_;
};

class VtkRunner final : public BenchRunner {
 public:
  VtkRunner(const DenseVolume& v, peers::VtkFilter f) : vtk_(v, f) {}
  std::size_t run(double iso) override { return vtk_.run(iso, true); }
  IndexedMesh mesh() const override { return vtk_.mesh(); }

 private:
  peers::VtkIsosurface vtk_;
};

class VdbRunner final : public BenchRunner {
 public:
  explicit VdbRunner(const DenseVolume& v) : vdb_(v) {}
  std::size_t run(double iso) override { return vdb_.run(iso); }
  IndexedMesh mesh() const override { return vdb_.mesh(); }

 private:
  peers::VdbIsosurface vdb_;
};

class CgalRunner final : public BenchRunner {
 public:
  explicit CgalRunner(const BenchInput& in) : scene_(in.scene), size_(in.voxel) {}
  std::size_t run(double iso) override {
    mesh_ = peers::cgal_surface_mesh(*scene_.field, iso, scene_.bounds, size_);
    return mesh_.triangles.size();
  }
  IndexedMesh mesh() const override { return mesh_; }

 private:
  const Scene& scene_;
  double size_;
  IndexedMesh mesh_;
};

}  // namespace

const std::vector<std::string>& bench_method_names() {
  static const std::vector<std::string> names = {"mc",      "mc33",    "mc-refine", "vtk-flying-edges", "vtk-marching-cubes",
                                                 "openvdb", "cgal-surface-mesher", "raymarch-iso"};
  return names;
}

bool meshes_the_field(const std::string& name) { return name == "cgal-surface-mesher"; }

bool renders_rays(const std::string& name) { return name == "raymarch-iso"; }

std::unique_ptr<BenchRunner> prepare_bench_method(const std::string& name, const BenchInput& in) {
  if (name == "mc") return std::make_unique<IsomeshRunner>(in.volume, MeshMethod::mc);
  if (name == "mc33") return std::make_unique<IsomeshRunner>(in.volume, MeshMethod::mc33);
  if (name == "mc-refine") return std::make_unique<RefinedRunner>(in);
  if (name == "vtk-flying-edges" || name == "vtk-marching-cubes") {
    peers::set_vtk_threads(in.threads);
    return std::make_unique<VtkRunner>(in.volume, name == "vtk-flying-edges" ? peers::VtkFilter::flying_edges : peers::VtkFilter::marching_cubes);
  }
  if (name == "openvdb") return std::make_unique<VdbRunner>(in.volume);
  if (name == "cgal-surface-mesher") return std::make_unique<CgalRunner>(in);
  if (renders_rays(name)) throw std::logic_error("bench: " + name + " renders an image; it has no mesh runner (bench_raymarch.h)");
  throw InputError("--method: unknown method '" + name + "' (known: " + join_names(bench_method_names()) + ")");
}

}  // namespace isomesh::cli
