#pragma once
// How long work reports how far it has come: a callback taking the fraction
// done, in [0, 1]. Work that runs in parallel may call it from any of its
// threads, also at the same time, so it must be cheap and thread-safe (the
// command's progress line locks and prints at most once a second). An empty
// callback means nobody asked.
#include <functional>

namespace isomesh {

using ProgressCallback = std::function<void(double fraction)>;

}  // namespace isomesh
