#pragma once
// Whether to print progress lines on stderr. Only when stderr is a terminal:
// there a person watches a long run, and a later error line follows progress
// they have already seen; a script or a log that captures stderr gets only
// the lines it can act on (an error is then exactly one line, warnings their
// own lines). Progress is not on stdout, which holds the summary that scripts
// read.
namespace isomesh::cli {

bool progress_wanted(bool quiet);

}  // namespace isomesh::cli
