#pragma once
// The one policy for every file isomesh writes (meshes, images, reports,
// CSV, charts, volumes):
// - a regular file is written to a short temporary name in its folder, every
//   write and the close checked, flushed to disk (fsync) and renamed into
//   place by commit(), then the folder synced: a failure or an interrupt
//   leaves nothing under a temporary name and the old target untouched, and
//   a crash after success leaves the whole file;
// - a target that exists and is no regular file (a device such as /dev/null,
//   a FIFO, a socket) is written in place, and "-" is standard output;
// - a symbolic link's target file is replaced, the link kept;
// - no output may replace a file this run reads (compared by device and inode).
#include "isomesh/core/interrupt_cleanup.h"
#include "isomesh/io/byte_sink.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

namespace isomesh {

// Sync outputs to disk before they are renamed into place (on by default; the
// command line's --no-sync turns it off).
void set_output_sync(bool on);
bool output_sync();

// Records a file (or folder) this run reads: no output may replace it.
void note_input_file(const std::filesystem::path& path);

// Checks, before any long work, that `target` could be written: its folder
// exists and is writable, it is not a folder and names no input file.
// Throws OutputError (exit code 2) naming the target.
void check_output(const std::filesystem::path& target);

// The name messages use for `target` ("standard output" for "-").
std::string output_name(const std::filesystem::path& target);
bool is_standard_output(const std::filesystem::path& target);  // "-"
// "-", or a name of what standard output is (/dev/stdout, the terminal, the pipe).
bool reaches_standard_output(const std::filesystem::path& target);
// "-" or an existing device, FIFO or socket: written in place, whatever its
// name says (commands then take the format from an option, not the extension).
bool written_in_place(const std::filesystem::path& target);

class OutputFile final : public ByteSink {
 public:
  // Opens the temporary file (or the target itself where it is written in
  // place). Throws OutputError for a target that cannot be made.
  explicit OutputFile(std::filesystem::path target);
  ~OutputFile() override;  // removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  using ByteSink::write;
  // Buffered; throws WriteError naming the target and the system's reason.
  void write(const void* data, std::size_t size) override;
  // A stream over write() for writers that need one (OpenVDB, nlohmann-json);
  // its failures are thrown by commit().
  std::ostream& stream();
  // Flushes, syncs, closes and renames into place; throws WriteError.
  void commit();

  const std::filesystem::path& target() const { return target_; }

 private:
  class StreamBuffer;
  void flush_buffer();
  void write_fd(const char* data, std::size_t size);
  std::int64_t seek(std::int64_t offset, int whence);  // -1 if it cannot
  [[noreturn]] void fail(const std::string& what, int error);

  std::filesystem::path target_;     // as the user named it
  std::filesystem::path final_;      // where the file ends up (a link's target)
  std::filesystem::path temp_;       // empty when written in place
  int fd_ = -1;
  bool owns_fd_ = true;
  bool in_place_ = false;
  bool committed_ = false;
  int stream_error_ = 0;
  std::uint64_t position_ = 0;  // where the next write goes (the fault seam's measure)
  std::string buffer_;
  std::unique_ptr<CleanupOnInterrupt> cleanup_;
  std::unique_ptr<StreamBuffer> streambuf_;
  std::unique_ptr<std::ostream> stream_;
};

// Writes `bytes` to `target` through an OutputFile and commits it.
void write_output(const std::filesystem::path& target, std::string_view bytes);

namespace detail {
// Test seam: every OutputFile fails its writes with `error` where the file
// would grow past `after_bytes` bytes (the failing write stores the bytes up
// to the limit first, as a full disk or a file size limit does). Negative
// after_bytes clears it.
void inject_write_fault(std::int64_t after_bytes, int error);
// Forgets the files note_input_file recorded (tests that reuse one process:
// a removed input's inode may come back as another file's).
void forget_input_files();
}  // namespace detail

}  // namespace isomesh
