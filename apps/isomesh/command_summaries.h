#pragma once
// Every command's name and one-line description, in the order of
// `isomesh --help`. The commands' own definitions take their description
// from here, and so does the front end (front_main.cpp), which lists every
// command but defines only those it runs itself.
#include <stdexcept>
#include <string_view>

namespace isomesh::cli {

struct CommandSummary {
  const char* name;
  const char* description;
};

inline constexpr CommandSummary kCommandSummaries[] = {
    {"extract", "Extract an isosurface mesh from a scene or a volume"},
    {"labels", "Mesh every label of a label map: a surface per label, or the interfaces between them"},
    {"sweep", "Mesh and measure at many thresholds, with each method: a table, CSV and a chart"},
    {"info", "Describe a volume: grid, orientation, values, histogram, thresholds to try"},
    {"render", "Ray-march a scene or a volume into an image"},
    {"view", "Open a VTK window on the mesh of a scene or a volume, beside the volume itself"},
    {"bench", "Speed against accuracy: every method on analytic scenes, timed and measured"},
    {"compare", "Compare the mesh of a volume with its ray-marched iso surface"},
    {"scenes", "List the built-in scenes, one line each"},
    {"formats", "List the volume and mesh file formats, the raw layout options and the world frames"},
};

inline const char* command_description(std::string_view name) {
  for (const CommandSummary& c : kCommandSummaries) {
    if (name == c.name) return c.description;
  }
  throw std::logic_error("no summary for the command " + std::string(name));
}

}  // namespace isomesh::cli
