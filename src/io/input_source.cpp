#include "isomesh/io/input_source.h"

#include "isomesh/io/output_file.h"

#include "isomesh/core/error.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/volume/histogram.h"
#include "isomesh/volume/threshold_suggestions.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace isomesh {
namespace fs = std::filesystem;
namespace {

std::string known_inputs() {
  std::string names;
  for (const std::string& n : builtin_scene_names()) names += (names.empty() ? "" : ", ") + n;
  std::string extensions;
  for (const std::string& e : volume_file_extensions()) extensions += (extensions.empty() ? "" : ", ") + e;
  return "a scene file (.json), a volume file (" + extensions + ", or a DICOM folder) or a built-in scene (" + names + ")";
}

}  // namespace

std::string to_string(InputKind kind) {
  switch (kind) {
    case InputKind::builtin_scene: return "built-in scene";
    case InputKind::scene_file: return "scene file";
    case InputKind::volume_file: return "volume file";
  }
  return "input";
}

InputKind classify_input(const std::string& input, const ReadOptions& read) {
  if (input.empty()) throw InputError("no input given: expected " + known_inputs());
  const fs::path path(input);
  const std::string ext = volume_file_extension(path);
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (read.raw) {
    if (!exists) throw InputError(input + ": no such file");
    return InputKind::volume_file;
  }
  if (!exists && is_builtin_scene(input)) return InputKind::builtin_scene;
  if (ext == ".json") {
    if (!exists) throw InputError(input + ": no such file");
    return InputKind::scene_file;
  }
  if (is_volume_path(path)) {
    if (!exists) throw InputError(input + ": no such file");
    return InputKind::volume_file;
  }
  if (exists) throw InputError(input + ": unknown input type '" + ext + "' (expected " + known_inputs() + ")");
  // A name without extension or folder part may be a mistyped scene; a path
  // without extension is a DICOM folder that is not there.
  if (ext.empty() && input.find('/') == std::string::npos) (void)builtin_scene(input);  // throws "unknown scene", with the list
  throw InputError(input + (ext.empty() ? ": no such file or folder" : ": no such file"));
}

double default_threshold(const LoadedInput& input) {
  if (input.default_iso) return *input.default_iso;
  return default_threshold(input.stored ? value_histogram(*input.stored, kSuggestionBins) : value_histogram(input.volume, kSuggestionBins));
}

LoadedInput load_input(const std::string& input, const VoxelizeOptions& voxelize_options, const ReadOptions& read,
                       bool keep_stored_type) {
  LoadedInput out;
  out.input = input;
  out.kind = classify_input(input, read);
  if (!read.grid_name.empty() && (out.kind != InputKind::volume_file || read.raw || volume_file_extension(input) != ".vdb")) {
    throw ParameterError("grid", read.grid_name, input + " is not an OpenVDB file (.vdb): only those have named grids");
  }
  if (read.frame != FrameChoice::automatic && out.kind != InputKind::volume_file) {
    throw ParameterError("frame", read.frame == FrameChoice::ras ? "ras" : read.frame == FrameChoice::lps ? "lps" : "index",
                         input + " is a scene, not a scan: it has no patient frame");
  }
  const auto start = std::chrono::steady_clock::now();
  // No output of this run may replace what it reads (output_file.h).
  if (out.kind != InputKind::builtin_scene) note_input_file(input);
  if (out.kind == InputKind::volume_file) {
    VolumeInfo info;
    SampleVolume samples = read_volume_samples(fs::path(input), read, &info);
    if (samples.is_float())
      out.volume = std::move(samples.floats());
    else if (keep_stored_type)
      out.stored = std::move(samples);
    else
      out.volume = std::move(samples).to_dense();
    for (const fs::path& f : info.files) note_input_file(f);
    out.description = info.format + " volume" + (info.sample_type.empty() ? "" : ", " + info.sample_type);
    out.volume_info = std::move(info);
  } else {
    Scene scene = out.kind == InputKind::builtin_scene ? builtin_scene(input) : load_scene_file(fs::path(input));
    out.description = scene.description;
    out.default_iso = scene.iso;
    const Box3 box = scene.bounds.empty() ? scene.field->bounds() : scene.bounds;
    out.volume = voxelize(*scene.field, box, voxelize_options);
    out.scene = std::move(scene);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace isomesh
