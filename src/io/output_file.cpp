#include "isomesh/io/output_file.h"

#include "isomesh/core/error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <streambuf>
#include <utility>
#include <vector>

namespace isomesh {
namespace fs = std::filesystem;
namespace {

std::atomic<bool> sync_outputs{true};
std::atomic<std::int64_t> fault_after{-1};
std::atomic<int> fault_error{0};

struct InputFile {
  dev_t device;
  ino_t inode;
  std::string name;
};
std::mutex inputs_mutex;
std::vector<InputFile> input_files;

constexpr std::size_t kBufferBytes = std::size_t(1) << 20;

bool is_stdout(const fs::path& target) { return target == "-"; }

std::string reason(int error) { return std::strerror(error); }

// The name of an input file that `st` is, or empty.
std::string input_named_by(const struct stat& st) {
  std::lock_guard<std::mutex> lock(inputs_mutex);
  for (const InputFile& f : input_files)
    if (f.device == st.st_dev && f.inode == st.st_ino) return f.name;
  return {};
}

// Where writing `target` really goes, and how.
struct Plan {
  fs::path final_path;  // a symbolic link's target, else the target
  bool in_place = false;
  bool exists = false;
  mode_t mode = 0;
};

Plan plan_output(const fs::path& target) {
  Plan plan;
  if (target.empty()) throw OutputError("output path is empty");
  if (is_stdout(target)) {
    plan.in_place = true;
    return plan;
  }
  const std::string name = target.string();
  plan.final_path = target;
  struct stat st {};
  const bool link = ::lstat(target.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
  if (::stat(target.c_str(), &st) == 0) {
    plan.exists = true;
    if (S_ISDIR(st.st_mode)) throw OutputError(name + ": is a folder, not a file");
    const std::string input = input_named_by(st);
    if (!input.empty())
      throw OutputError(name + ": is " + (input == name ? "the input" : "the same file as the input " + input) +
                        "; refusing to overwrite it (choose another output name)");
    if (!S_ISREG(st.st_mode)) {
      // A device, FIFO or socket (or a link to one, such as /dev/stdout):
      // written in place, through the name given, never replaced by a file.
      if (::access(target.c_str(), W_OK) != 0) throw OutputError(name + ": not writable (" + reason(errno) + ")");
      plan.in_place = true;
      return plan;
    }
    plan.mode = st.st_mode & 07777;
  }
  if (link) {
    // The file the link names is replaced; the link stays.
    std::error_code ec;
    plan.final_path = fs::weakly_canonical(target, ec);
    if (ec) throw OutputError(name + ": cannot follow the symbolic link (" + ec.message() + ")");
  }
  const fs::path dir = plan.final_path.has_parent_path() ? plan.final_path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw OutputError(name + ": folder '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0) throw OutputError(name + ": folder '" + dir.string() + "' is not writable");
  return plan;
}

void sync_folder(const fs::path& file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // the rename is done; a folder that cannot sync changes nothing we could mend
  ::close(fd);
}

}  // namespace

// A put area in front of OutputFile::write; a failure is kept for commit().
class OutputFile::StreamBuffer final : public std::streambuf {
 public:
  explicit StreamBuffer(OutputFile& out) : out_(out), area_(std::size_t(1) << 16) { setp(area_.data(), area_.data() + area_.size()); }
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }
  // Seeking (OpenVDB's archive writes its grid offsets back) works in the
  // temporary file; in-place targets (pipes, devices) cannot seek.
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode which) override {
    if (!(which & std::ios_base::out) || !drain()) return pos_type(off_type(-1));
    const int whence = dir == std::ios_base::beg ? SEEK_SET : dir == std::ios_base::cur ? SEEK_CUR : SEEK_END;
    return pos_type(off_type(out_.seek(std::int64_t(off), whence)));
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override { return seekoff(off_type(pos), std::ios_base::beg, which); }

 private:
  bool drain() {
    const std::size_t n = std::size_t(pptr() - pbase());
    setp(area_.data(), area_.data() + area_.size());
    if (n == 0 || out_.stream_error_) return out_.stream_error_ == 0;
    try {
      out_.write(area_.data(), n);
      return true;
    } catch (const WriteError&) {
      return false;  // stream_error_ was set by fail()
    }
  }
  OutputFile& out_;
  std::vector<char> area_;
};

void set_output_sync(bool on) { sync_outputs.store(on); }
bool output_sync() { return sync_outputs.load(); }

void note_input_file(const fs::path& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return;
  std::lock_guard<std::mutex> lock(inputs_mutex);
  for (const InputFile& f : input_files)
    if (f.device == st.st_dev && f.inode == st.st_ino) return;
  input_files.push_back({st.st_dev, st.st_ino, path.string()});
}

void check_output(const fs::path& target) { plan_output(target); }

std::string output_name(const fs::path& target) { return is_stdout(target) ? "standard output" : target.string(); }

bool is_standard_output(const fs::path& target) { return is_stdout(target); }

bool reaches_standard_output(const fs::path& target) {
  if (is_stdout(target)) return true;
  struct stat out {}, st {};
  return !target.empty() && ::fstat(STDOUT_FILENO, &out) == 0 && ::stat(target.c_str(), &st) == 0 && out.st_dev == st.st_dev &&
         out.st_ino == st.st_ino;
}

bool written_in_place(const fs::path& target) {
  struct stat st {};
  return is_stdout(target) || (!target.empty() && ::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode));
}

OutputFile::OutputFile(fs::path target) : target_(std::move(target)) {
  const Plan plan = plan_output(target_);
  final_ = plan.final_path;
  in_place_ = plan.in_place;
  if (is_stdout(target_)) {
    fd_ = STDOUT_FILENO;
    owns_fd_ = false;
  } else if (in_place_) {
    fd_ = ::open(final_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) throw OutputError(output_name(target_) + ": cannot open (" + reason(errno) + ")");
  } else {
    // A short hidden name in the same folder (rename is then atomic); short,
    // so that a target name near the file system's limit still has one.
    static std::atomic<unsigned> counter{0};
    const fs::path dir = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
    for (int attempt = 0; fd_ < 0; ++attempt) {
      temp_ = dir / (".isomesh-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".tmp");
      cleanup_ = std::make_unique<CleanupOnInterrupt>(temp_);
      fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd_ >= 0) break;
      const int e = errno;
      cleanup_.reset();
      if (e == EEXIST && attempt < 100) continue;  // left by an earlier process of the same number
      temp_.clear();
      if (e == ENOSPC || e == EDQUOT || e == EIO)
        throw WriteError(output_name(target_) + ": cannot write (" + reason(e) + ")");
      throw OutputError(output_name(target_) + ": cannot create a file in its folder (" + reason(e) + ")");
    }
    // Replacing a file keeps its permissions.
    if (plan.exists) ::fchmod(fd_, plan.mode);
  }
  buffer_.reserve(kBufferBytes);
}

OutputFile::~OutputFile() {
  stream_.reset();
  if (fd_ >= 0 && owns_fd_) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::fail(const std::string& what, int error) {
  if (stream_error_ == 0) stream_error_ = error;
  throw WriteError(output_name(target_) + ": " + what + " (" + reason(error) + ")");
}

void OutputFile::write_fd(const char* data, std::size_t size) {
  const std::int64_t limit = fault_after.load();
  int injected = 0;
  if (limit >= 0 && position_ + size > std::uint64_t(limit)) {
    size = std::size_t(std::uint64_t(limit) - std::min<std::uint64_t>(position_, std::uint64_t(limit)));
    injected = fault_error.load();
  }
  while (size > 0) {
    const ssize_t w = ::write(fd_, data, size);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
    }
    if (w == 0) fail("cannot write", EIO);
    data += w;
    size -= std::size_t(w);
    position_ += std::uint64_t(w);
  }
  if (injected) fail("cannot write", injected);
}

void OutputFile::flush_buffer() {
  if (buffer_.empty()) return;
  std::string pending;
  pending.swap(buffer_);
  buffer_.reserve(kBufferBytes);
  write_fd(pending.data(), pending.size());
}

void OutputFile::write(const void* data, std::size_t size) {
  if (stream_error_) fail("cannot write", stream_error_);
  if (committed_) throw std::logic_error("OutputFile: write after commit");
  const char* p = static_cast<const char*>(data);
  if (buffer_.size() + size <= kBufferBytes) {
    buffer_.append(p, size);
    return;
  }
  flush_buffer();
  if (size >= kBufferBytes) write_fd(p, size);
  else buffer_.append(p, size);
}

std::int64_t OutputFile::seek(std::int64_t offset, int whence) {
  if (in_place_) return -1;
  try {
    flush_buffer();
  } catch (const WriteError&) {
    return -1;
  }
  const off_t at = ::lseek(fd_, off_t(offset), whence);
  if (at >= 0) position_ = std::uint64_t(at);
  return std::int64_t(at);
}

std::ostream& OutputFile::stream() {
  if (!stream_) {
    streambuf_ = std::make_unique<StreamBuffer>(*this);
    stream_ = std::make_unique<std::ostream>(streambuf_.get());
  }
  return *stream_;
}

void OutputFile::commit() {
  if (committed_) return;
  if (stream_) stream_->flush();
  if (stream_error_) fail("cannot write", stream_error_);
  flush_buffer();
  if (in_place_) {
    if (owns_fd_) {
      const int fd = std::exchange(fd_, -1);
      if (::close(fd) != 0 && errno != EINTR) fail("cannot write", errno);
    }
    committed_ = true;
    note_output_finished();
    return;
  }
  if (output_sync() && ::fsync(fd_) != 0) fail("cannot write", errno);
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0 && errno != EINTR) fail("cannot write", errno);
  // Readers may have named more input files since the output was opened
  // (a header's detached data file): check again just before replacing.
  struct stat st {};
  if (::stat(final_.c_str(), &st) == 0) {
    const std::string input = input_named_by(st);
    if (!input.empty())
      throw OutputError(output_name(target_) + ": is the same file as the input " + input + "; refusing to overwrite it");
  }
  if (cleanup_) cleanup_->renaming();
  if (::rename(temp_.c_str(), final_.c_str()) != 0) fail("cannot rename the written file into place", errno);
  committed_ = true;
  if (cleanup_) cleanup_->release();
  note_output_finished();
  if (output_sync()) sync_folder(final_);
}

void write_output(const fs::path& target, std::string_view bytes) {
  OutputFile out(target);
  out.write(bytes);
  out.commit();
}

namespace detail {
void inject_write_fault(std::int64_t after_bytes, int error) {
  fault_error.store(error);
  fault_after.store(after_bytes);
}

void forget_input_files() {
  std::lock_guard<std::mutex> lock(inputs_mutex);
  input_files.clear();
}
}  // namespace detail

}  // namespace isomesh
