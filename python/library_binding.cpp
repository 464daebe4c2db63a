// The library in Python, numpy-first: volumes read from files (samples as an
// array over the library's own buffer), scenes and their samples, meshes
// (arrays over the mesher's buffers, their figures, their files) and volume
// renders. Each call hands its work to the library with the GIL released.
#include "bindings.h"
#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/field/scene.h"
#include "isomesh/io/image_writer.h"
#include "isomesh/io/input_source.h"
#include "isomesh/io/label_names.h"
#include "isomesh/io/mesh_writer.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesh/component_filter.h"
#include "isomesh/mesh/labeled_mesh.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/label_surfaces.h"
#include "isomesh/mesher/method.h"
#include "isomesh/render/camera.h"
#include "isomesh/render/default_transfer.h"
#include "isomesh/render/occupancy_grid.h"
#include "isomesh/render/tone_map.h"
#include "isomesh/render/view_defaults.h"
#include "isomesh/render/volume_marcher.h"
#include "isomesh/volume/block_range.h"
#include "isomesh/volume/histogram.h"
#include "isomesh/volume/threshold_suggestions.h"
#include "isomesh/volume/volume_field.h"
#include "isomesh/volume/voxelizer.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <variant>

namespace isomesh::python {
namespace {

// A volume and what its file said.
struct Volume {
  SampleVolume samples;
  std::string name;                 // the path, or the scene's name
  std::optional<VolumeInfo> info;   // files only
};

struct Mesh {
  IndexedMesh mesh;
  std::optional<ComponentFilterReport> pieces;  // what the last component filter dropped
};

// The surfaces of a label map's labels (isomesh labels): a label per
// triangle, two for interfaces; the names that came with the file.
struct LabelMesh {
  LabeledMesh mesh;
  LabelNames names;
  double voxel_volume = 1.0;
  std::vector<LabelCount> counts;
};

py::dict pieces_dict(const ComponentFilterReport& r) {
  py::dict d;
  d["before"] = r.components;
  d["dropped"] = r.dropped;
  d["dropped_triangles"] = r.dropped_triangles;
  d["dropped_area"] = r.dropped_area;
  d["area_before"] = r.area;
  return d;
}

ComponentFilter component_filter(std::size_t keep_largest, std::size_t min_triangles, double min_area) {
  if (!(min_area >= 0.0) || !std::isfinite(min_area)) throw InputError("min_area: a finite area of 0 or more");
  return {keep_largest, min_triangles, min_area};
}

py::dtype stored_dtype(StoredType t) {
  switch (t) {
    case StoredType::uint8: return py::dtype::of<std::uint8_t>();
    case StoredType::int8: return py::dtype::of<std::int8_t>();
    case StoredType::uint16: return py::dtype::of<std::uint16_t>();
    case StoredType::int16: return py::dtype::of<std::int16_t>();
    case StoredType::float32: break;
  }
  return py::dtype::of<float>();
}

// samples[k, j, i], over the volume's own buffer (kept alive by `owner`).
py::array sample_array(const py::object& owner) {
  Volume& v = owner.cast<Volume&>();
  const Index3 d = v.samples.dims();
  const auto b = py::ssize_t(stored_bytes(v.samples.type()));
  void* data = v.samples.is_float() ? static_cast<void*>(v.samples.floats().data()) : v.samples.stored_data();
  return py::array(stored_dtype(v.samples.type()), {py::ssize_t(d[2]), py::ssize_t(d[1]), py::ssize_t(d[0])},
                   {b * d[0] * d[1], b * d[0], b}, data, owner);
}

py::tuple triple(const Vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

// An array of shape (rows, 3) over a mesh buffer kept alive by `owner`.
template <typename Element, typename Buffer>
py::object rows_of_three(const Buffer& buffer, const py::object& owner) {
  return py::array(py::dtype::of<Element>(), {py::ssize_t(buffer.size()), py::ssize_t(3)},
                   {py::ssize_t(3 * sizeof(Element)), py::ssize_t(sizeof(Element))}, reinterpret_cast<const Element*>(buffer.data()),
                   owner);
}

py::dict measures_dict(const MeshMeasures& m) {
  py::dict d;
  d["vertices"] = m.vertices;
  d["triangles"] = m.triangles;
  d["edges"] = m.edges;
  d["area"] = m.area;
  d["volume"] = m.closed() ? py::object(py::float_(m.volume)) : py::object(py::none());  // none for an open mesh
  d["signed_volume"] = m.volume;
  d["euler"] = m.euler;
  d["components"] = m.components;
  d["boundary_edges"] = m.boundary_edges;
  d["boundary_loops"] = m.boundary_loops;
  d["non_manifold_edges"] = m.non_manifold_edges;
  d["inconsistent_edges"] = m.inconsistent_edges;
  d["non_manifold_vertices"] = m.non_manifold_vertices;
  d["degenerate_triangles"] = m.degenerate_triangles;
  d["invalid_triangles"] = m.invalid_triangles;
  d["coincident_vertices"] = m.coincident_vertices;
  d["isolated_vertices"] = m.isolated_vertices;
  d["closed"] = m.closed();
  d["manifold"] = m.manifold();
  d["oriented"] = m.oriented();
  return d;
}

MeshMethod method_named(const std::string& name) { return mesh_method_from_name(name); }

MeshOptions mesh_options(double min_edge_fraction, bool normals) {
  MeshOptions o;
  o.min_edge_fraction = min_edge_fraction;
  o.compute_normals = normals;
  return o;
}


std::shared_ptr<Volume> read(const std::filesystem::path& path, const std::string& frame) {
  auto v = std::make_shared<Volume>();
  v->name = path.string();
  VolumeInfo info;
  ReadOptions options;
  const std::optional<FrameChoice> choice = frame_choice_from_name(frame);
  if (!choice) throw InputError("frame: 'auto', 'ras', 'lps' or 'index', not '" + frame + "'");
  options.frame = *choice;
  {
    py::gil_scoped_release unlocked;
    v->samples = read_volume_samples(path, options, &info);
  }
  v->info = std::move(info);
  return v;
}

std::shared_ptr<Volume> voxelized(const Scene& scene, Index resolution, int threads) {
  auto v = std::make_shared<Volume>();
  v->name = scene.name;
  py::gil_scoped_release unlocked;
  ThreadLimit limit(threads);
  const Box3 box = scene.bounds.empty() ? scene.field->bounds() : scene.bounds;
  v->samples = SampleVolume(voxelize(*scene.field, box, {resolution, 0.0}));
  return v;
}

// A numpy array as samples[k, j, i] of a grid with this spacing and origin
// (x, y, z), read in place.
ArrayView array_view(const py::array& a, const std::vector<double>& spacing, const std::vector<double>& origin) {
  if (!readable_in_place(a))
    throw InputError("volume: a 3-D array of uint8, int8, uint16, int16, uint32, int32, float32 or float64 is needed "
                     "(native byte order, strides of whole elements)");
  if (spacing.size() != 3 || origin.size() != 3) throw InputError("spacing and origin: three numbers each (x, y, z)");
  ArrayView v = numpy_view(a, {2, 1, 0});
  for (int c = 0; c < 3; ++c) {
    if (!(spacing[std::size_t(c)] > 0.0)) throw InputError("spacing: must be positive");
    v.geometry.spacing[c] = spacing[std::size_t(c)];
    v.geometry.origin[c] = origin[std::size_t(c)];
  }
  return v;
}

std::shared_ptr<Mesh> extract(const py::object& source, std::optional<double> iso, const std::string& method, Index resolution,
                              std::optional<int> threads, double min_edge_fraction, bool normals, const std::vector<double>& spacing,
                              const std::vector<double>& origin, std::size_t keep_largest, std::size_t min_triangles, double min_area) {
  const MeshMethod m = method_named(method);
  const ComponentFilter pieces = component_filter(keep_largest, min_triangles, min_area);
  const MeshOptions o = mesh_options(min_edge_fraction, normals);
  const int t = threads.value_or(0);
  auto out = std::make_shared<Mesh>();
  if (py::isinstance<Volume>(source)) {
    const Volume& v = source.cast<const Volume&>();
    py::gil_scoped_release unlocked;
    ThreadLimit limit(t);
    out->mesh = extract_isosurface(v.samples, iso ? *iso : default_threshold(value_histogram(v.samples, kSuggestionBins)), m, o);
  } else if (py::isinstance<Scene>(source)) {
    const Scene& s = source.cast<const Scene&>();
    py::gil_scoped_release unlocked;
    ThreadLimit limit(t);
    const Box3 box = s.bounds.empty() ? s.field->bounds() : s.bounds;
    out->mesh = extract_isosurface(voxelize(*s.field, box, {resolution, 0.0}), iso.value_or(s.iso), m, o);
  } else if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
    const std::string input = py::str(py::module_::import("os").attr("fspath")(source));
    py::gil_scoped_release unlocked;
    ThreadLimit limit(t);
    LoadedInput in = load_input(input, {resolution, 0.0}, {}, true);
    const double level = iso ? *iso : default_threshold(in);
    out->mesh = in.stored ? extract_isosurface(*in.stored, level, m, o) : extract_isosurface(in.volume, level, m, o);
  } else if (py::isinstance<py::array>(source)) {
    const py::array a = source.cast<py::array>();
    const ArrayView view = array_view(a, spacing, origin);
    if (!iso) throw InputError("iso: needed for an array (or use marching_cubes, which takes the middle of the range)");
    py::gil_scoped_release unlocked;
    ThreadLimit limit(t);
    out->mesh = extract_isosurface(view, *iso, m, o);
  } else {
    throw InputError("extract: the source is a Volume, a Scene, a numpy array, or a path or scene name");
  }
  if (pieces.active()) {
    py::gil_scoped_release unlocked;
    out->pieces = filter_components(out->mesh, pieces);
  }
  return out;
}

// A numpy array of labels as a SampleVolume (a copy: the label meshers read
// SampleVolumes): 8- and 16-bit integers at their type, 32-bit integers and
// floats as floats, which must hold the labels exactly.
SampleVolume label_array(const py::array& a, const std::vector<double>& spacing, const std::vector<double>& origin) {
  const ArrayView view = array_view(a, spacing, origin);
  const GridGeometry& g = view.geometry;
  const ElementType type = view.type;
  auto fill = [&](auto* out) {
    visit(view, [&](auto reader) {
      for (Index k = 0; k < g.nz(); ++k)
        for (Index j = 0; j < g.ny(); ++j)
          for (Index i = 0; i < g.nx(); ++i) {
            const Index n = g.linear(i, j, k);
            out[n] = static_cast<std::remove_pointer_t<decltype(out)>>(reader.samples[i * view.strides[0] + j * view.strides[1] + k * view.strides[2]]);
          }
    });
  };
  const std::optional<StoredType> stored = type == ElementType::uint8    ? std::optional(StoredType::uint8)
                                           : type == ElementType::int8   ? std::optional(StoredType::int8)
                                           : type == ElementType::uint16 ? std::optional(StoredType::uint16)
                                           : type == ElementType::int16  ? std::optional(StoredType::int16)
                                                                         : std::nullopt;
  if (stored) {
    SampleVolume v(g, *stored);
    switch (*stored) {
      case StoredType::uint8: fill(static_cast<std::uint8_t*>(v.stored_data())); break;
      case StoredType::int8: fill(static_cast<std::int8_t*>(v.stored_data())); break;
      case StoredType::uint16: fill(static_cast<std::uint16_t*>(v.stored_data())); break;
      case StoredType::int16: fill(static_cast<std::int16_t*>(v.stored_data())); break;
      case StoredType::float32: break;
    }
    return v;
  }
  DenseVolume f(g);
  visit(view, [&](auto reader) {
    for (Index k = 0; k < g.nz(); ++k)
      for (Index j = 0; j < g.ny(); ++j)
        for (Index i = 0; i < g.nx(); ++i) {
          const double x = double(reader.samples[i * view.strides[0] + j * view.strides[1] + k * view.strides[2]]);
          if (x != double(float(x)))
            throw InputError("labels: sample (" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) +
                             ") is " + std::to_string(x) + ", which a float does not hold exactly");
          f.at(i, j, k) = float(x);
        }
  });
  return SampleVolume(std::move(f));
}

std::shared_ptr<LabelMesh> labels(const py::object& source, const std::optional<std::vector<Label>>& chosen, Label background,
                                  bool multi_material, int smooth, std::optional<int> threads, const std::vector<double>& spacing,
                                  const std::vector<double>& origin) {
  if (smooth < 0 || smooth > 10000) throw InputError("smooth: the number of iterations must lie in 0..10000");
  auto out = std::make_shared<LabelMesh>();
  std::optional<SampleVolume> own;
  const SampleVolume* volume = nullptr;
  if (py::isinstance<Volume>(source)) {
    const Volume& v = source.cast<const Volume&>();
    volume = &v.samples;
    if (v.info) out->names = names_beside(v.name);
  } else if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
    const std::string input = py::str(py::module_::import("os").attr("fspath")(source));
    if (classify_input(input) != InputKind::volume_file)
      throw InputError(input + ": labels meshes a label map (a volume file of integer labels), not a procedural scene");
    out->names = names_beside(input);
    py::gil_scoped_release unlocked;
    own = read_volume_samples(input);
    volume = &*own;
  } else if (py::isinstance<py::array>(source)) {
    own = label_array(source.cast<py::array>(), spacing, origin);
    volume = &*own;
  } else {
    throw InputError("labels: the source is a Volume, a numpy array of labels, or a path");
  }
  py::gil_scoped_release unlocked;
  ThreadLimit limit(threads.value_or(0));
  LabelOptions o;
  o.labels = chosen;
  o.background = background;
  out->counts = label_counts(*volume);
  const Vec3 h = volume->geometry().spacing;
  out->voxel_volume = h.x * h.y * h.z;
  if (multi_material || smooth > 0) {
    InterfaceOptions i;
    i.smoothing_iterations = smooth;
    out->mesh = label_interfaces(*volume, o, i);
  } else {
    out->mesh = label_surfaces(*volume, o);
  }
  return out;
}

// A render of the volume itself (the command's --mode volume), as 8-bit sRGB
// RGBA rows, row 0 at the top.
py::array render(const py::object& source, std::pair<int, int> size, const std::optional<std::string>& transfer_text, double step,
                 double shadow_step, std::optional<double> optical_depth, double ambient, Index resolution,
                 std::optional<int> threads, double exposure, const std::string& tone_map_name) {
  const auto [width, height] = size;
  if (width < 1 || height < 1 || width > 16384 || height > 16384) throw InputError("size: width and height from 1 to 16384");
  if (!(step > 0.0) || !(shadow_step > 0.0)) throw InputError("step and shadow_step: must be positive (voxels)");
  if (!(ambient >= 0.0 && std::isfinite(ambient))) throw InputError("ambient: must be a number >= 0");
  if (!(std::abs(exposure) <= 64.0)) throw InputError("exposure: must lie in -64..64 stops");
  ToneMap tone = ToneMap::none;
  try {
    tone = tone_map_from_name(tone_map_name);
  } catch (const std::exception&) {
    throw InputError("tone_map: unknown tone map '" + tone_map_name + "'");
  }
  std::string frame;  // the patient frame of a scan's positions, as read
  std::optional<Scene> scene;
  std::optional<DenseVolume> volume;
  std::string name;
  bool hounsfield = false;
  if (py::isinstance<Scene>(source)) {
    scene = source.cast<Scene>();
  } else if (py::isinstance<Volume>(source)) {
    const Volume& v = source.cast<const Volume&>();
    name = v.name;
    hounsfield = v.info && v.info->hounsfield;
    if (v.info) frame = v.info->frame;
    SampleVolume copy = v.samples;
    volume = std::move(copy).to_dense();
  } else if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
    name = py::str(py::module_::import("os").attr("fspath")(source));
    const InputKind kind = classify_input(name);
    if (kind == InputKind::builtin_scene) scene = builtin_scene(name);
    else if (kind == InputKind::scene_file) scene = load_scene_file(name);
    else {
      py::gil_scoped_release unlocked;
      LoadedInput in = load_input(name, {resolution, 0.0}, {}, false);
      hounsfield = in.volume_info && in.volume_info->hounsfield;
      if (in.volume_info) frame = in.volume_info->frame;
      volume = std::move(in.volume);
    }
  } else {
    throw InputError("render: the source is a Volume, a Scene, or a path or scene name");
  }

  ColorImage image;
  {
    py::gil_scoped_release unlocked;
    ThreadLimit limit(threads.value_or(0));
    std::optional<VolumeField> volume_field;
    const Field* field = nullptr;
    Box3 bounds;
    double voxel = 0.0;
    if (scene) {
      field = scene->field.get();
      bounds = scene->bounds.empty() ? field->bounds() : scene->bounds;
      const Vec3 s = bounds.size();
      voxel = std::max({s.x, s.y, s.z}) / double(resolution);
    } else {
      volume_field.emplace(*volume);
      field = &*volume_field;
      bounds = volume_field->bounds();
      const Vec3 h = volume->geometry().spacing;
      voxel = std::min({h.x, h.y, h.z});
    }
    const TransferFunction transfer = transfer_text ? parse_transfer(*transfer_text)
                                      : scene      ? default_scene_transfer(*scene, *field, bounds)
                                                   : default_volume_transfer(*volume, hounsfield, name);
    VolumeRenderOptions o;
    o.step = step * voxel;
    o.shadow_step = shadow_step * voxel;
    o.bounds = bounds;
    o.extinction = optical_depth.value_or(transfer.optical_depth()) / glm::length(bounds.size());
    const OccupancyGrid occupancy =
        volume ? OccupancyGrid(BlockRange(*volume, 8), transfer) : OccupancyGrid::from_field(*field, bounds, transfer);
    o.skip = &occupancy;
    o.ambient = Vec3(ambient);
    // The command's view: what is visible framed, scans upright from the front.
    const ViewDefaults view = view_defaults(frame == "index" ? std::nullopt : patient_frame_from_code(frame));
    o.lights = view.lights;
    Box3 visible = visible_box(volume ? &*volume : nullptr, *field, bounds, transfer, kFramedDensity);
    if (visible.empty()) visible = Box3::intersect(occupancy.occupied_box(), bounds);
    if (visible.empty()) throw InputError(name + ": the transfer function maps every value to density 0: the image would be empty");
    image = render_volume(*field, transfer, default_camera(view, visible, width, height), o).color;
    for (std::size_t i = 0; i < image.size(); ++i) image.data()[i].a = 1.0f;
    expose_and_tone_map(image, exposure, tone);
  }
  py::array_t<std::uint8_t> rgba({py::ssize_t(height), py::ssize_t(width), py::ssize_t(4)});
  std::uint8_t* out = rgba.mutable_data();
  for (std::size_t p = 0; p < image.size(); ++p) {
    const glm::vec4 c = image.data()[p];
    out[4 * p] = srgb_byte(c.r);
    out[4 * p + 1] = srgb_byte(c.g);
    out[4 * p + 2] = srgb_byte(c.b);
    out[4 * p + 3] = 255;  // the background is part of the picture, as in the command's PNG
  }
  return rgba;
}

}  // namespace

void add_library(py::module_& m) {
  py::class_<Volume, std::shared_ptr<Volume>>(m, "Volume", "A volume: samples on a grid, and what its file said.")
      .def_property_readonly("samples", &sample_array,
                             "The samples as stored, samples[k, j, i] (x fastest), over the volume's own memory (no copy).")
      .def_property_readonly("dims", [](const Volume& v) { const Index3 d = v.samples.dims(); return py::make_tuple(d[0], d[1], d[2]); },
                             "Samples along x, y, z (i, j, k).")
      .def_property_readonly("spacing", [](const Volume& v) { return triple(v.samples.geometry().spacing); }, "Sample spacing along i, j, k.")
      .def_property_readonly("origin", [](const Volume& v) { return triple(v.samples.geometry().origin); }, "World position of sample (0, 0, 0).")
      .def_property_readonly("axes",
                             [](const Volume& v) {
                               const glm::dmat3& a = v.samples.geometry().axes;
                               py::array_t<double> out({3, 3});
                               for (int r = 0; r < 3; ++r)
                                 for (int c = 0; c < 3; ++c) out.mutable_at(r, c) = a[c][r];
                               return out;
                             },
                             "3 x 3 array whose columns are the world directions of the i, j and k axes.")
      .def_property_readonly("value_range",
                             [](const Volume& v) { const ValueRange r = v.samples.range(); return py::make_tuple(r.min, r.max); },
                             "(min, max) of the values (after the file's rescale), NaN and infinities left out.")
      .def_property_readonly("value_table",
                             [](const Volume& v) -> py::object {
                               if (v.samples.is_float()) return py::none();
                               return py::array_t<float>(py::ssize_t(v.samples.value_table().size()), v.samples.value_table().data());
                             },
                             "Integer samples: the value of stored s at s - lowest (the file's rescale); None for floats.")
      .def_property_readonly("format", [](const Volume& v) { return v.info ? v.info->format : std::string("scene"); })
      .def_property_readonly("frame", [](const Volume& v) { return v.info ? v.info->frame : std::string(); },
                             "The world frame of spacing, origin and axes: 'RAS', 'LPS', 'index', or '' (no patient frame).")
      .def_property_readonly("file_frame", [](const Volume& v) { return v.info ? v.info->file_frame : std::string(); },
                             "The patient frame the file names ('RAS', 'LPS', 'LAS'), or ''.")
      .def_property_readonly("sample_type", [](const Volume& v) { return v.info ? v.info->sample_type : std::string("float32"); })
      .def_property_readonly("modality", [](const Volume& v) { return v.info ? v.info->modality : std::string(); })
      .def_property_readonly("hounsfield", [](const Volume& v) { return v.info && v.info->hounsfield; })
      .def_property_readonly("rescale", [](const Volume& v) {
        return v.info ? py::make_tuple(v.info->rescale_slope, v.info->rescale_intercept) : py::make_tuple(1.0, 0.0);
      }, "(slope, intercept): value = slope * stored + intercept.")
      .def_property_readonly("files", [](const Volume& v) {
        std::vector<std::string> f;
        if (v.info) for (const auto& p : v.info->files) f.push_back(p.string());
        return f;
      })
      .def_property_readonly("notes", [](const Volume& v) { return v.info ? v.info->notes : std::vector<std::string>{}; })
      .def_property_readonly("name", [](const Volume& v) { return v.name; })
      .def("__repr__", [](const Volume& v) {
        const Index3 d = v.samples.dims();
        return "<isomesh.Volume " + v.name + ": " + std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]) +
               " " + to_string(v.samples.type()) + ">";
      });

  py::class_<Mesh, std::shared_ptr<Mesh>>(m, "Mesh", "A triangle mesh: vertex positions (world), triangles, vertex normals.")
      .def_property_readonly("vertices", [](const py::object& self) { return rows_of_three<float>(self.cast<Mesh&>().mesh.positions, self); },
                             "(V, 3) float32 positions, over the mesh's own memory.")
      .def_property_readonly("faces", [](const py::object& self) { return rows_of_three<std::uint32_t>(self.cast<Mesh&>().mesh.triangles, self); },
                             "(F, 3) uint32 vertex indices, counter-clockwise seen from outside.")
      .def_property_readonly("normals",
                             [](const py::object& self) -> py::object {
                               const Mesh& me = self.cast<Mesh&>();
                               if (me.mesh.normals.empty()) return py::none();
                               return rows_of_three<float>(me.mesh.normals, self);
                             },
                             "(V, 3) float32 unit normals pointing outward, or None.")
      .def("measure",
           [](const Mesh& me) {
             MeshMeasures mm;
             {
               py::gil_scoped_release unlocked;
               mm = measure_mesh(me.mesh);
             }
             return measures_dict(mm);
           },
           "The mesh's figures, as `isomesh extract --stats` gives them: vertices, triangles, edges, area, volume\n"
           "(None for an open mesh, which encloses nothing), signed_volume (of the triangles, defined for any mesh),\n"
           "euler, components, boundary_edges, boundary_loops, non_manifold_edges, inconsistent_edges,\n"
           "non_manifold_vertices, degenerate_triangles, invalid_triangles, coincident_vertices,\n"
           "isolated_vertices, closed, manifold, oriented.")
      .def("write",
           [](const Mesh& me, const std::filesystem::path& path, bool ascii, bool normals, const std::optional<std::string>& format) {
             MeshWriteOptions o;
             o.ascii = ascii;
             o.normals = normals;
             if (format) {
               o.format = mesh_format_named(*format);
               if (!o.format) throw InputError("format " + *format + ": unknown (valid: " + mesh_format_list() + ")");
             }
             py::gil_scoped_release unlocked;
             write_mesh(path, me.mesh, o);
           },
           py::arg("path"), py::kw_only(), py::arg("ascii") = false, py::arg("normals") = true, py::arg("format") = py::none(),
           "Writes the mesh as PLY, OBJ, STL, OFF or VTP (by the extension, or `format`), as `isomesh extract -o` does:\n"
           "to a temporary name, then renamed into place.")
      .def(
          "filter_components",
          [](Mesh& me, std::size_t keep_largest, std::size_t min_triangles, double min_area) {
            const ComponentFilter f = component_filter(keep_largest, min_triangles, min_area);
            {
              py::gil_scoped_release unlocked;
              me.pieces = filter_components(me.mesh, f);
            }
            return pieces_dict(*me.pieces);
          },
          py::kw_only(), py::arg("keep_largest") = 0, py::arg("min_triangles") = 0, py::arg("min_area") = 0.0,
          "Drops the connected pieces (vertex-connected, as measure()'s components) with fewer than `min_triangles`\n"
          "triangles or less than `min_area` area, then all but the `keep_largest` of largest area (0: no limit),\n"
          "in place, as `isomesh extract --min-component` and `--keep-largest` do. Returns what `pieces` gives.")
      .def_property_readonly(
          "pieces", [](const Mesh& me) { return me.pieces ? py::object(pieces_dict(*me.pieces)) : py::object(py::none()); },
          "What the last component filter dropped: before (pieces), dropped, dropped_triangles, dropped_area,\n"
          "area_before; None when no filter was applied.")
      .def_property_readonly("vertex_count", [](const Mesh& me) { return me.mesh.vertex_count(); })
      .def_property_readonly("triangle_count", [](const Mesh& me) { return me.mesh.triangle_count(); })
      .def("__repr__", [](const Mesh& me) {
        return "<isomesh.Mesh: " + std::to_string(me.mesh.vertex_count()) + " vertices, " + std::to_string(me.mesh.triangle_count()) +
               " triangles>";
      });

  py::class_<LabelMesh, std::shared_ptr<LabelMesh>>(
      m, "LabelMesh",
      "The surfaces of a label map's labels (labels()): a mesh with a label per triangle (`labels`), and for interfaces\n"
      "the label in front of each (`outside_labels`).")
      .def_property_readonly("vertices", [](const py::object& self) { return rows_of_three<float>(self.cast<LabelMesh&>().mesh.mesh.positions, self); },
                             "(V, 3) float32 positions (world), over the mesh's own memory.")
      .def_property_readonly("faces", [](const py::object& self) { return rows_of_three<std::uint32_t>(self.cast<LabelMesh&>().mesh.mesh.triangles, self); },
                             "(F, 3) uint32 vertex indices, counter-clockwise seen from outside their label.")
      .def_property_readonly("labels",
                             [](const py::object& self) {
                               const auto& l = self.cast<LabelMesh&>().mesh.inside;
                               return py::array(py::dtype::of<Label>(), {py::ssize_t(l.size())}, {py::ssize_t(sizeof(Label))}, l.data(), self);
                             },
                             "(F,) int32: the label each triangle bounds (behind it: its normal points out of it).")
      .def_property_readonly("outside_labels",
                             [](const py::object& self) -> py::object {
                               const auto& l = self.cast<LabelMesh&>().mesh.outside;
                               if (l.empty()) return py::none();
                               return py::array(py::dtype::of<Label>(), {py::ssize_t(l.size())}, {py::ssize_t(sizeof(Label))}, l.data(), self);
                             },
                             "(F,) int32 for interfaces: the label in front of each triangle; None for per-label surfaces.")
      .def_property_readonly("names", [](const LabelMesh& me) {
        py::dict d;
        for (const auto& [label, style] : me.names) d[py::int_(label)] = style.name;
        return d;
      }, "{label: name} from the tables that came with the file (as isomesh labels finds them), else empty.")
      .def("surface",
           [](const LabelMesh& me, Label label) {
             IndexedMesh s;
             {
               py::gil_scoped_release unlocked;
               s = label_surface(me.mesh, label);
             }
             const auto nv = py::ssize_t(s.positions.size()), nt = py::ssize_t(s.triangles.size());
             py::array v = owning_array<MeshBuffer<Vec3f>, float>(std::move(s.positions), {nv, 3});
             py::array f = owning_array<MeshBuffer<Triangle>, std::uint32_t>(std::move(s.triangles), {nt, 3});
             return py::make_tuple(v, f);
           },
           py::arg("label"),
           "One label's closed surface as (vertices, faces) arrays: its triangles wound outward (interface triangles\n"
           "with the label in front reversed), with only the vertices they use.")
      .def("figures",
           [](const LabelMesh& me) {
             std::vector<LabelFigures> f;
             {
               py::gil_scoped_release unlocked;
               const IndexedMesh& m = me.mesh.mesh;
               Box3 b;
               for (const Vec3f& p : m.positions) b.expand(Vec3(p));
               f = label_figures(me.mesh, b.empty() ? Vec3(0.0) : 0.5 * (b.lo + b.hi));
             }
             std::map<Label, std::uint64_t> voxels;
             for (const LabelCount& c : me.counts) voxels[c.label] = c.samples;
             py::list rows;
             for (const LabelFigures& x : f) {
               py::dict d;
               d["label"] = x.label;
               const auto it = me.names.find(x.label);
               d["name"] = it == me.names.end() ? std::string() : it->second.name;
               d["triangles"] = x.triangles;
               d["area"] = x.area;
               d["volume"] = x.volume;
               d["voxels"] = voxels[x.label];
               d["voxel_volume"] = double(voxels[x.label]) * me.voxel_volume;
               rows.append(d);
             }
             return rows;
           },
           "Per label, as isomesh labels' table: label, name, triangles, area, volume (enclosed by its surface, by the\n"
           "divergence theorem), voxels and voxel_volume (voxels times the voxel's volume).")
      .def("write",
           [](const LabelMesh& me, const std::filesystem::path& path, bool ascii) {
             MeshWriteOptions o;
             o.ascii = ascii;
             o.normals = false;
             if (me.mesh.interfaces())
               o.face_properties = {{"inside_label", me.mesh.inside.data()}, {"outside_label", me.mesh.outside.data()}};
             else
               o.face_properties = {{"label", me.mesh.inside.data()}};
             py::gil_scoped_release unlocked;
             write_mesh(path, me.mesh.mesh, o);
           },
           py::arg("path"), py::kw_only(), py::arg("ascii") = false,
           "Writes PLY (an int face property per label column), VTP (cell data) or OBJ (a group where the label changes).")
      .def("__repr__", [](const LabelMesh& me) {
        return "<isomesh.LabelMesh: " + std::to_string(labels_in(me.mesh).size()) + " labels, " +
               std::to_string(me.mesh.mesh.triangle_count()) + " triangles" + (me.mesh.interfaces() ? ", interfaces>" : ">");
      });

  py::class_<Scene>(m, "Scene", "A procedural density: a built-in scene or a scene file.")
      .def_readonly("name", &Scene::name)
      .def_readonly("description", &Scene::description)
      .def_readonly("iso", &Scene::iso, "The scene's threshold.")
      .def_property_readonly("bounds", [](const Scene& s) {
        const Box3 b = s.bounds.empty() ? s.field->bounds() : s.bounds;
        return py::make_tuple(triple(b.lo), triple(b.hi));
      }, "((x0, y0, z0), (x1, y1, z1)): the region that is voxelized.")
      .def("sample",
           [](const Scene& s, Index resolution, std::optional<int> threads) {
             auto v = voxelized(s, resolution, threads.value_or(0));
             DenseVolume& d = v->samples.floats();
             const Index3 n = d.dims();
             return py::array(py::dtype::of<float>(), {py::ssize_t(n[2]), py::ssize_t(n[1]), py::ssize_t(n[0])},
                              {py::ssize_t(4 * n[0] * n[1]), py::ssize_t(4 * n[0]), py::ssize_t(4)}, d.data(), py::cast(v));
           },
           py::kw_only(), py::arg("resolution") = 128, py::arg("threads") = py::none(),
           "The field at the nodes of a grid of `resolution` voxels across the bounds' longest side (plus one voxel of\n"
           "margin), as a float32 array samples[k, j, i]. voxelize() gives the same with its grid.")
      .def("voxelize", [](const Scene& s, Index resolution, std::optional<int> threads) { return voxelized(s, resolution, threads.value_or(0)); },
           py::kw_only(), py::arg("resolution") = 128, py::arg("threads") = py::none(), "The sampled field as a Volume (samples and grid).")
      .def("__repr__", [](const Scene& s) { return "<isomesh.Scene " + s.name + ": " + s.description + ">"; });

  m.def("read_volume", &read, py::arg("path"), py::kw_only(), py::arg("frame") = "auto",
        "Reads a volume file (NRRD, NIfTI, MetaImage, VTK, INRIMAGE, OpenVDB, a DICOM folder) as `isomesh extract` does;\n"
        "8- and 16-bit integer samples stay at their type. `frame`: the world frame of a scan's spacing, origin and\n"
        "axes, as `--frame` chooses it: 'auto' (RAS+ for files with a patient frame, else as stored), 'ras', 'lps',\n"
        "'index' (sample indices).");
  m.def("scene", [](const std::string& name) {
    // The command's rules and messages for INPUT (unknown scene, no such file).
    const InputKind kind = classify_input(name);
    if (kind == InputKind::builtin_scene) return builtin_scene(name);
    if (kind == InputKind::scene_file) return load_scene_file(name);
    throw InputError(name + ": a volume file, not a scene (use read_volume)");
  }, py::arg("name"), "A built-in scene by name (scene_names()) or a scene file (.json).");
  m.def("scene_names", &builtin_scene_names, "The built-in scenes' names.");
  m.def("extract", &extract, py::arg("source"), py::arg("iso") = py::none(), py::kw_only(), py::arg("method") = "mc",
        py::arg("resolution") = 128, py::arg("threads") = py::none(), py::arg("min_edge_fraction") = 1e-6, py::arg("normals") = true,
        py::arg("spacing") = std::vector<double>{1.0, 1.0, 1.0}, py::arg("origin") = std::vector<double>{0.0, 0.0, 0.0},
        py::arg("keep_largest") = 0, py::arg("min_triangles") = 0, py::arg("min_area") = 0.0);
  m.def("labels", &labels, py::arg("source"), py::kw_only(), py::arg("labels") = py::none(), py::arg("background") = 0,
        py::arg("multi_material") = false, py::arg("smooth") = 0, py::arg("threads") = py::none(),
        py::arg("spacing") = std::vector<double>{1.0, 1.0, 1.0}, py::arg("origin") = std::vector<double>{0.0, 0.0, 0.0});
  m.def("render", &render, py::arg("source"), py::kw_only(), py::arg("size") = std::pair<int, int>{512, 512},
        py::arg("transfer") = py::none(), py::arg("step") = 0.5, py::arg("shadow_step") = 1.0, py::arg("optical_depth") = py::none(),
        py::arg("ambient") = 0.1, py::arg("resolution") = 128, py::arg("threads") = py::none(), py::arg("exposure") = 0.0,
        py::arg("tone_map") = "filmic");
}

}  // namespace isomesh::python
