#pragma once
// What the libraries print on their own (VTK's output window and logger)
// must not reach stderr beside isomesh's one-line error: by default it is
// dropped (the readers and writers turn what matters into their own
// messages); with verbose each message is one prefixed line on stderr.
namespace isomesh {

void route_library_messages(bool verbose);

}  // namespace isomesh
