#include "progress.h"

#include <unistd.h>

namespace isomesh::cli {

bool progress_wanted(bool quiet) { return !quiet && ::isatty(STDERR_FILENO) == 1; }

}  // namespace isomesh::cli
