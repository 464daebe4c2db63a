#pragma once
// Turns the INPUT argument of a command into a volume: a built-in scene name,
// a scene file (.json) or a volume file (every format read_volume takes; with
// a raw layout, any file). Procedural inputs are voxelized; files are read.
#include "isomesh/field/scene.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/voxelizer.h"

#include <optional>
#include <string>

namespace isomesh {

enum class InputKind { builtin_scene, scene_file, volume_file };
std::string to_string(InputKind kind);

struct LoadedInput {
  std::string input;         // as given
  InputKind kind = InputKind::builtin_scene;
  std::string description;   // one line
  std::optional<Scene> scene;          // procedural inputs only
  std::optional<double> default_iso;   // the scene's threshold, if it has one
  std::optional<VolumeInfo> volume_info;  // volume files only
  DenseVolume volume;
  // With load_input's keep_stored_type, a volume file's 8- and 16-bit
  // integer samples at their type; `volume` is then empty.
  std::optional<SampleVolume> stored;
  double seconds = 0.0;      // voxelizing or reading

  const GridGeometry& geometry() const { return stored ? stored->geometry() : volume.geometry(); }
  ValueRange range() const { return stored ? stored->range() : volume.range(); }
};

// Which kind of input `input` names; throws InputError naming the problem
// (no such file, unknown scene, unknown file type). With read.raw set, any
// existing file is a volume file.
InputKind classify_input(const std::string& input, const ReadOptions& read = {});

// Throws InputError if `read` asks for what the input cannot give (a grid
// name for anything but an OpenVDB file).
// The threshold meshing takes when none is given: the scene's own, else
// Otsu's threshold of the volume's samples (volume/threshold_suggestions.h's
// default_threshold, of the stored samples where they are kept).
double default_threshold(const LoadedInput& input);

LoadedInput load_input(const std::string& input, const VoxelizeOptions& voxelize, const ReadOptions& read = {},
                       bool keep_stored_type = false);

}  // namespace isomesh
