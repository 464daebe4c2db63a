// isomesh labels LABELMAP -o OUT [--labels all|L,A-B] [--background V] [--multi-material]
//                [--smooth N] [--split] [--names FILE] [--stats FILE.json]
//
// Its own command rather than `extract --labels`: it takes no threshold or
// method, and its outputs (a surface per label, interfaces tagged with two
// labels, one file per label) and figures (a table per label) are not
// extract's.
#include "labels_command.h"

#include "command_summaries.h"
#include "label_selection.h"
#include "option_checks.h"
#include "progress.h"
#include "report.h"
#include "volume_options.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/input_source.h"
#include "isomesh/io/label_names.h"
#include "isomesh/io/mesh_writer.h"
#include "isomesh/io/output_file.h"
#include "isomesh/mesh/labeled_mesh.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/label_surfaces.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace isomesh::cli {
namespace {

struct LabelsArgs {
  std::string input;
  std::string output;
  std::string labels = "all";
  Label background = 0;
  bool multi_material = false;
  int smooth = 0;
  bool split = false;
  std::string names;
  std::string format;
  std::string stats;
  bool ascii = false;
  bool quiet = false;
  int threads = 0;
  VolumeArgs volume;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string name_of(const LabelNames& names, Label l) {
  const auto it = names.find(l);
  return it == names.end() ? std::string() : it->second.name;
}

std::array<std::uint8_t, 3> color_of(const LabelNames& names, Label l) {
  const auto it = names.find(l);
  return it != names.end() && it->second.color ? *it->second.color : palette_color(l);
}

// OUT.ext -> OUT_{label}_{name}.ext (the name left out where there is none).
std::filesystem::path split_name(const std::filesystem::path& out, Label l, const std::string& name) {
  std::string stem = out.stem().string() + "_" + std::to_string(l);
  if (!name.empty()) stem += "_" + file_name_part(name);
  return out.parent_path() / (stem + out.extension().string());
}

// Each label's surface as a mesh of its own, all in one (no vertex shared
// between labels): what a smoothed run writes without --multi-material.
LabeledMesh separate_surfaces(const LabeledMesh& net, const LabelTriangles& index, Label background) {
  LabeledMesh out;
  for (std::size_t n = 0; n < index.labels.size(); ++n) {
    if (index.labels[n] == background) continue;
    const IndexedMesh one = label_surface(net, index, n);
    const VertexId base = VertexId(out.mesh.positions.size());
    out.mesh.positions.insert(out.mesh.positions.end(), one.positions.begin(), one.positions.end());
    for (Triangle t : one.triangles) {
      for (VertexId& v : t) v += base;
      out.mesh.triangles.push_back(t);
      out.inside.push_back(index.labels[n]);
    }
  }
  return out;
}

void run_labels(const LabelsArgs& args) {
  note_input_file(args.input);
  std::optional<MeshFormat> format = args.format.empty() ? mesh_format_for(args.output) : mesh_format_named(args.format);
  if (!format)
    throw InputError(args.format.empty() ? output_name(args.output) + ": unknown mesh format '" +
                                               std::filesystem::path(args.output).extension().string() + "' (use " + mesh_format_list() + ")"
                                         : "--format: unknown mesh format '" + args.format + "' (use " + mesh_format_list() + ")");
  check_mesh_format_writable(*format);
  if (!args.split && (*format == MeshFormat::stl || *format == MeshFormat::off))
    throw InputError(output_name(args.output) + ": " + (*format == MeshFormat::stl ? "STL" : "OFF") +
                     " cannot hold per-face labels: write .ply, .vtp or .obj, or one file per label with --split");
  if (args.split && written_in_place(args.output)) throw InputError("--split: writes one file per label, not to " + args.output);
  if (!args.split) check_output(args.output);
  if (!args.stats.empty()) check_output(args.stats);
  check_distinct_outputs({{"-o", args.output}, {"--stats", args.stats}});
  if (args.volume.downsample != 1) throw InputError("--downsample: labels cannot be averaged (use --roi to take a part)");
  const std::optional<std::vector<Label>> chosen = parse_label_selection(args.labels);
  ThreadLimit limit(args.threads);
  ProgressLine progress("labels", args.quiet);

  if (classify_input(args.input, args.volume.read_options()) != InputKind::volume_file)
    throw InputError(args.input + ": labels meshes a label map (a volume file of integer labels), not a procedural scene");
  LabelNames names;
  std::vector<std::filesystem::path> name_files;
  if (!args.names.empty()) {
    names = read_label_names(args.names);
    name_files.push_back(args.names);
  } else {
    names = names_beside(args.input, &name_files);
  }

  ReadOptions read = args.volume.read_options();
  LoadedInput in = load_input(args.input, {}, read, /*keep_stored_type=*/args.volume.roi.empty());
  args.volume.reduce(in);
  std::optional<SampleVolume> samples(in.stored ? std::move(*in.stored) : SampleVolume(std::move(in.volume)));
  in.stored.reset();
  const GridGeometry grid = samples->geometry();
  const std::vector<LabelCount> counts = label_counts(*samples);

  LabelOptions lopt;
  lopt.labels = chosen;
  lopt.background = args.background;
  lopt.progress = progress.phase("meshing", double(grid.sample_count()), "samples");
  const bool interfaces = args.multi_material || args.smooth > 0;
  auto t = std::chrono::steady_clock::now();
  InterfaceOptions iopt;
  iopt.smoothing_iterations = args.smooth;
  InterfaceCounts interface_counts;
  LabeledMesh mesh = interfaces ? label_interfaces(*samples, lopt, iopt, &interface_counts) : label_surfaces(*samples, lopt);
  const double mesh_seconds = seconds_since(t);
  samples.reset();  // not needed past meshing: its memory goes back before the figures and the write

  t = std::chrono::steady_clock::now();
  LabelTriangles index = triangles_by_label(mesh);
  // Each label's surface measured once: its triangles, area and volume too.
  std::vector<MeshMeasures> shapes(index.labels.size());  // per label of `index`
  tbb::parallel_for(std::size_t(0), index.labels.size(), [&](std::size_t n) {
    // The background's surface in the interfaces is every other label's: not in the table.
    if (!(interfaces && index.labels[n] == args.background)) shapes[n] = measure_mesh(label_surface(mesh, index, n));
  });
  const double measure_seconds = seconds_since(t);

  // The labels' names and colours go into the files.
  std::vector<std::string> comments;
  for (Label l : index.labels) {
    const auto c = color_of(names, l);
    comments.push_back("label " + std::to_string(l) + " " + (name_of(names, l).empty() ? "-" : name_of(names, l)) + " color " +
                       std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]));
  }
  MeshWriteOptions wopt;
  wopt.ascii = args.ascii;
  wopt.format = format;
  wopt.comments = comments;
  wopt.group_name = [&names](Label l) {
    const std::string n = name_of(names, l);
    return std::to_string(l) + (n.empty() ? "" : "_" + file_name_part(n));
  };
  t = std::chrono::steady_clock::now();
  std::vector<std::string> written;
  if (args.split) {
    // Every file checked before the first is written: a folder that cannot take them all gets none.
    for (const Label l : index.labels)
      if (!(interfaces && l == args.background)) check_output(split_name(args.output, l, name_of(names, l)));
    for (std::size_t n = 0; n < index.labels.size(); ++n) {
      const Label l = index.labels[n];
      if (interfaces && l == args.background) continue;  // the background's "surface" is every other label's
      const std::filesystem::path path = split_name(args.output, l, name_of(names, l));
      MeshWriteOptions one = wopt;
      one.comments = {comments[n]};
      write_mesh(path, label_surface(mesh, index, n), one);
      written.push_back(path.string());
    }
  } else {
    // The one-file outputs need no index past the figures: its memory goes back before the write.
    if (!(interfaces && !args.multi_material)) MeshBuffer<std::uint32_t>().swap(index.triangles);
    LabeledMesh separate;
    LabeledMesh& out = interfaces && !args.multi_material ? (separate = separate_surfaces(mesh, index, args.background)) : mesh;
    if (*format == MeshFormat::obj) sort_by_label(out);  // one group per label
    if (out.interfaces())
      wopt.face_properties = {{"inside_label", out.inside.data()}, {"outside_label", out.outside.data()}};
    else
      wopt.face_properties = {{"label", out.inside.data()}};
    wopt.progress = progress.phase("writing", double(out.mesh.positions.size() + out.mesh.triangles.size()), "vertices and triangles");
    write_mesh(args.output, out.mesh, wopt);
    written.push_back(args.output);
  }
  const double write_seconds = seconds_since(t);
  progress.done();

  Report r;
  add_input(r, in, grid);
  if (!name_files.empty()) {
    std::string line;
    nlohmann::json files = nlohmann::json::array();
    for (const auto& f : name_files) {
      line += (line.empty() ? "" : ", ") + f.string();
      files.push_back(f.string());
    }
    r.add("names", files, line + " (" + std::to_string(names.size()) + " labels)");
  }
  const std::string unit = length_unit(in);
  const double voxel_volume = grid.spacing.x * grid.spacing.y * grid.spacing.z;
  std::size_t present = 0;
  for (const LabelCount& c : counts) present += c.label != args.background;
  r.add("labels_present", present, std::to_string(present) + " besides the background " + std::to_string(args.background));
  r.add("labels_meshed", index.labels.size() - (interfaces ? std::size_t(std::count(index.labels.begin(), index.labels.end(), args.background)) : 0));
  r.add("surfaces", interfaces ? nlohmann::json(args.multi_material ? "interfaces" : "per label, from the interfaces")
                               : nlohmann::json("per label"),
        interfaces ? std::string(args.multi_material ? "interfaces, each once (inside_label, outside_label per triangle)"
                                                     : "one per label, taken from the shared interfaces") +
                         (args.smooth > 0 ? ", smoothed " + std::to_string(args.smooth) + " iterations, each vertex kept in its cell"
                                          : ", unsmoothed: faces between voxels")
                   : "one per label, discrete marching cubes (vertices at edge midpoints)");
  r.add("vertices", mesh.mesh.positions.size());
  r.add("triangles", mesh.mesh.triangles.size());
  if (mesh.interfaces()) {
    std::map<std::pair<Label, Label>, std::size_t> pairs;
    for (std::size_t t2 = 0; t2 < mesh.inside.size(); ++t2)
      ++pairs[{std::min(mesh.inside[t2], mesh.outside[t2]), std::max(mesh.inside[t2], mesh.outside[t2])}];
    r.add("interfaces", pairs.size(), std::to_string(pairs.size()) + " pairs of labels that touch");
    // From the volume (label_surfaces.h's InterfaceCounts): measuring the whole mesh would take a few times its memory.
    const std::size_t junctions = interface_counts.junction_edges;
    r.add("non_manifold_edges", junctions,
          std::to_string(junctions) + " (edges where three or more labels meet, shared by their interfaces)");
  }
  r.add("seconds", {{"read", in.seconds}, {"mesh", mesh_seconds}, {"measure", measure_seconds}, {"write", write_seconds}},
        "read " + format_number(in.seconds, 3) + ", mesh " + format_number(mesh_seconds, 3) + ", measure " +
            format_number(measure_seconds, 3) + ", write " + format_number(write_seconds, 3));

  // The table: one row per meshed label.
  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream table;
  const std::string u2 = unit.empty() ? "" : " " + unit + "²", u3 = unit.empty() ? "" : " " + unit + "³";
  // Widths in characters: the units' ² and ³ take two bytes each.
  table << std::setw(7) << "label" << "  " << std::left << std::setw(24) << "name" << std::right << std::setw(10) << "voxels" << "  "
        << std::setw(12 + (unit.empty() ? 0 : 1)) << ("voxel vol" + u3) << std::setw(10) << "triangles" << "  "
        << std::setw(12 + (unit.empty() ? 0 : 1)) << ("area" + u2) << "  " << std::setw(12 + (unit.empty() ? 0 : 1)) << ("volume" + u3)
        << std::setw(8) << "ratio" << "  closed manifold euler\n";
  std::map<Label, std::uint64_t> voxels;
  for (const LabelCount& c : counts) voxels[c.label] = c.samples;
  for (std::size_t n = 0; n < index.labels.size(); ++n) {
    const Label l = index.labels[n];
    if (interfaces && l == args.background) continue;
    const MeshMeasures& s = shapes[n];
    const double vv = double(voxels[l]) * voxel_volume;
    // Without a boundary the enclosed volume is defined, manifold or not
    // (the interfaces' label surfaces touch themselves along edges where a
    // label's voxels meet diagonally).
    const bool closed = s.boundary_edges == 0;
    const double ratio = vv > 0.0 ? s.volume / vv : 0.0;
    rows.push_back({{"label", l}, {"name", name_of(names, l)}, {"voxels", voxels[l]}, {"voxel_volume", vv}, {"triangles", s.triangles},
                    {"area", s.area}, {"volume", closed ? nlohmann::json(s.volume) : nlohmann::json(nullptr)},
                    {"signed_volume", s.volume}, {"volume_ratio", closed ? nlohmann::json(ratio) : nlohmann::json(nullptr)},
                    {"closed", closed}, {"boundary_edges", s.boundary_edges}, {"non_manifold_edges", s.non_manifold_edges}, {"manifold", s.manifold()}, {"euler", s.euler}, {"components", s.components}});
    std::string name = name_of(names, l);
    if (name.size() > 23) name = name.substr(0, 22) + "~";
    table << std::setw(7) << l << "  " << std::left << std::setw(24) << (name.empty() ? "-" : name) << std::right << std::setw(10)
          << voxels[l] << "  " << std::setw(12) << format_number(vv) << std::setw(10) << s.triangles << "  " << std::setw(12)
          << format_number(s.area) << "  " << std::setw(12) << (closed ? format_number(s.volume) : "open") << std::setw(8)
          << (closed ? format_number(ratio, 4) : "-") << "  " << std::setw(6) << (closed ? "yes" : "no") << std::setw(9)
          << (s.manifold() ? "yes" : "no") << std::setw(6) << s.euler << "\n";
  }
  r.add_json("labels", rows);
  std::string outputs = written.size() == 1 ? written.front() : std::to_string(written.size()) + " files, " + written.front() + " …";
  r.add("output", written.size() == 1 ? nlohmann::json(written.front()) : nlohmann::json(written), outputs);
  if (!args.quiet) {
    std::ostream& out = summary_stream({args.output, args.stats});
    r.print(out);
    out << "\n" << table.str();
  }
  if (!args.stats.empty()) r.save(args.stats);
}

}  // namespace

void add_labels_command(CLI::App& app) {
  auto args = std::make_shared<LabelsArgs>();
  CLI::App* cmd = app.add_subcommand("labels", command_description("labels"));
  cmd->footer(std::string(
      "LABELMAP is a volume file of integer labels (a segmentation or an atlas), in any format\n"
      "extract reads; float samples must hold integers. Every label is meshed in one pass.\n"
      "By default each label gets its own closed surface, by discrete marching cubes (vertices\n"
      "at edge midpoints; the triangles of mc on the label's 0/1 field, and of VTK's\n"
      "vtkDiscreteFlyingEdges3D): two touching labels each get a copy of their interface.\n"
      "--multi-material writes the interfaces instead, each once (SurfaceNets: a vertex in every\n"
      "cell with two or more labels, a quad between every two voxels of different labels), each\n"
      "triangle tagged with the label behind it (inside_label) and in front (outside_label);\n"
      "unsmoothed, each label's part encloses exactly its voxels. --smooth relaxes that mesh\n"
      "(Taubin steps, each vertex kept within its cell, junction curves along themselves); the\n"
      "per-label surfaces are then taken from it, so touching labels' surfaces coincide.\n"
      "One file (-o OUT.ply, .vtp or .obj) holds every label: a per-face property (PLY int,\n"
      "VTP cell data) or an OBJ group per label; --split writes OUT_{label}_{name}.ext per label.\n"
      "Names and colours: --names FILE (lines 'VALUE NAME [R G B]'), else a table beside the\n"
      "input (aal.nii.gz: aal.nii.txt and aal.nii.lut), else a 3D Slicer .seg.nrrd's segments;\n"
      "they go into file names, PLY comments, VTP field data and the figures.\n") +
      volume_help);
  cmd->add_option("input", args->input, "Label map: a volume file of integer labels")->required()->check(non_empty());
  cmd->add_option("-o,--output", args->output, "Output mesh file (.ply, .vtp, .obj; .stl and .off with --split)")->required()->check(non_empty());
  cmd->add_option("--labels", args->labels, "Labels to mesh: all (but the background), or a list and ranges: 3,7,10-20")
      ->capture_default_str();
  cmd->add_option("--background", args->background, "The label that is not meshed (empty space)")->check(non_empty())->capture_default_str();
  cmd->add_flag("--multi-material", args->multi_material, "Write the interfaces between labels, each once, tagged with both labels");
  cmd->add_option("--smooth", args->smooth, "Smoothing iterations of the interface mesh (each vertex kept in its cell; 0: none)")
      ->check(whole_in(0, 10000))
      ->capture_default_str();
  cmd->add_flag("--split", args->split, "One file per label: OUT_{label}_{name}.ext");
  cmd->add_option("--names", args->names, "Label names (and colours): lines 'VALUE NAME [R G B]'")->check(non_empty());
  cmd->add_option("--format", args->format, "Mesh format when the output's name does not say it: " + mesh_format_list())->check(non_empty());
  cmd->add_option("--stats", args->stats, "Also write the printed figures, and the table per label, as JSON")->check(non_empty());
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")->check(whole_in(0, 4096))->capture_default_str();
  add_volume_options(*cmd, args->volume);
  cmd->add_flag("--ascii", args->ascii, "Write text PLY / VTP instead of binary");
  cmd->add_flag("--quiet,-q", args->quiet, "Do not print the summary");
  cmd->callback([args] { run_labels(*args); });
}

}  // namespace isomesh::cli
