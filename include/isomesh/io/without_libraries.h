#pragma once
// A program can link the io layer's stand-ins for its code that calls VTK or
// OpenVDB (the object library isomesh_io_without_libraries, ahead of
// isomesh_io) to start without loading either library: the front end
// `isomesh` does, and hands the command on to isomesh-full when an input
// needs one of them. The stand-ins throw LibraryNeeded; it is no
// std::exception, so that no error handler on the way takes it for an error.
#include <string>

namespace isomesh {

struct LibraryNeeded {
  std::string what;  // e.g. "VTK, to read .vti files"
};

}  // namespace isomesh
