#pragma once
// What a run stopped by SIGINT, SIGTERM or SIGHUP must undo: the temporary
// files of outputs in progress (and private temporary folders), and child
// processes it started. The handler removes them, prints one line and exits
// with 128 + the signal number. Registered paths live in fixed slots, so the
// handler neither allocates nor locks (async-signal-safe).
#include <sys/types.h>

#include <filesystem>

namespace isomesh {

// Installs the handlers for SIGINT, SIGTERM and SIGHUP; ignores SIGPIPE and
// SIGXFSZ, so that a closed pipe or a file size limit is a failed write
// (EPIPE, EFBIG) with its one-line error instead of a silent death.
void install_interrupt_cleanup();

// While alive, `path` is removed if the run is interrupted (a folder after
// the files: it must then be empty of everything but registered files).
class CleanupOnInterrupt {
 public:
  enum class Kind { file, folder };
  explicit CleanupOnInterrupt(const std::filesystem::path& path, Kind kind = Kind::file);
  ~CleanupOnInterrupt();
  CleanupOnInterrupt(const CleanupOnInterrupt&) = delete;
  CleanupOnInterrupt& operator=(const CleanupOnInterrupt&) = delete;
  void release();  // no longer remove it (the output was renamed into place)
  // The file is about to be renamed into place: an interrupt that then finds
  // it gone counts it as finished (its line says outputs were kept).
  void renaming();

 private:
  int slot_ = -1;
};

// While alive, the child process `pid` is killed (SIGKILL) if the run is interrupted.
class KillOnInterrupt {
 public:
  explicit KillOnInterrupt(pid_t pid);
  ~KillOnInterrupt();
  KillOnInterrupt(const KillOnInterrupt&) = delete;
  KillOnInterrupt& operator=(const KillOnInterrupt&) = delete;

 private:
  int slot_ = -1;
};

// Counts outputs renamed into place, so that the interrupt's line can say whether any were.
void note_output_finished();

}  // namespace isomesh
