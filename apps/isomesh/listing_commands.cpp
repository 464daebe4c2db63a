#include "listing_commands.h"

#include "command_summaries.h"
#include "volume_options.h"

#include "isomesh/field/scene.h"

#include <algorithm>
#include <iostream>

namespace isomesh::cli {

void add_scenes_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("scenes", command_description("scenes"));
  cmd->footer("Each name is an INPUT for extract, sweep, info, render, view and compare; --iso defaults to the\n"
              "threshold shown. Scene files (.json) describe others (docs/inputs.md, Scene files).");
  cmd->callback([] {
    const std::vector<std::string> names = builtin_scene_names();
    std::size_t width = 0;
    for (const std::string& n : names) width = std::max(width, n.size());
    for (const std::string& n : names) {
      const Scene s = builtin_scene(n);
      std::cout << n << std::string(width + 2 - n.size(), ' ') << s.description << " (iso " << s.iso << ")\n";
    }
  });
}

void add_formats_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("formats", command_description("formats"));
  cmd->callback([] {
    std::cout << volume_formats_text
              << "\nMesh outputs (-o), by extension: .ply and .stl binary (text with --ascii), .obj and .off\n"
                 "text, .vtp VTK XML polydata (binary, text with --ascii); --format names one for '-' (stdout).\n";
  });
}

}  // namespace isomesh::cli
