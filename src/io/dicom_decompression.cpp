#include "dicom_decompression.h"

#include "dicom_parser.h"

#include "isomesh/core/error.h"

#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageReader.h>
#include <gdcmImageWriter.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>

#include <fcntl.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define ISOMESH_LEAK_CHECKED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISOMESH_LEAK_CHECKED 1
#endif
#endif
#ifdef ISOMESH_LEAK_CHECKED
#include <sanitizer/lsan_interface.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace isomesh::detail {
namespace {

std::atomic<bool> codec_messages{false};

// The codecs GDCM calls (libjpeg, pvrg-jpeg, CharLS, OpenJPEG) print to
// stdout and stderr on their own; that would break the command's one-line
// errors and its summaries. Held while decoding (on the reading thread,
// where nothing else prints), unless --verbose asked for them.
class QuietStandardStreams {
 public:
  QuietStandardStreams() {
    if (codec_messages) return;
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null < 0) return;
    saved_[0] = ::dup(1);
    saved_[1] = ::dup(2);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::close(null);
  }
  ~QuietStandardStreams() {
    if (saved_[0] < 0) return;
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::dup2(saved_[0], 1);
    ::dup2(saved_[1], 2);
    ::close(saved_[0]);
    ::close(saved_[1]);
  }
  QuietStandardStreams(const QuietStandardStreams&) = delete;
  QuietStandardStreams& operator=(const QuietStandardStreams&) = delete;

 private:
  int saved_[2] = {-1, -1};
};

// GDCM 3.0 leaks when a codec fails on damaged data:
// ImageChangeTransferSyntax::Change returns early without freeing the pixel
// buffer it made, the PVRG fallback for lossless JPEG never frees the names
// tempnam gives it, and the JPEG codec's memory manager is not destroyed on an
// error. Under LeakSanitizer, allocations made on this thread while GDCM
// decodes are not reported (the leaks are GDCM's and are freed at exit; the
// glibc frames of tempnam stop the fast unwinder before any frame a
// suppression could name). Everything of ours in that scope is RAII-owned.
class ThirdPartyLeaksIgnored {
 public:
#ifdef ISOMESH_LEAK_CHECKED
  ThirdPartyLeaksIgnored() { __lsan_disable(); }
  ~ThirdPartyLeaksIgnored() { __lsan_enable(); }
#else
  ThirdPartyLeaksIgnored() = default;
#endif
  ThirdPartyLeaksIgnored(const ThirdPartyLeaksIgnored&) = delete;
  ThirdPartyLeaksIgnored& operator=(const ThirdPartyLeaksIgnored&) = delete;
};

// Encapsulated pixel data ends with a sequence delimitation item; GDCM
// decodes a file cut short inside its fragments as if it were whole.
bool has_sequence_delimiter(const std::vector<std::uint8_t>& bytes) {
  static constexpr std::uint8_t kDelimiter[8] = {0xFE, 0xFF, 0xDD, 0xE0, 0, 0, 0, 0};
  return std::search(bytes.begin(), bytes.end(), std::begin(kDelimiter), std::end(kDelimiter)) != bytes.end();
}

}  // namespace

void set_dicom_codec_messages(bool shown) { codec_messages = shown; }

std::vector<std::uint8_t> decompress_dicom(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  // GDCM's own messages would go to stderr: the failures are told below, in one line.
  gdcm::Trace::SetWarning(false);
  gdcm::Trace::SetError(false);
  gdcm::Trace::SetDebug(false);
  const std::string uid = dicom_transfer_syntax(bytes.data(), bytes.size(), source);
  const std::string syntax = transfer_syntax_name(uid) + (transfer_syntax_name(uid) == uid ? "" : " (" + uid + ")");
  if (gdcm::TransferSyntax::GetTSType(uid.c_str()) == gdcm::TransferSyntax::TS_END)
    throw InputError(source + ": unsupported transfer syntax " + (syntax == uid ? "'" + uid + "'" : syntax) +
                     " (neither uncompressed nor one GDCM decodes)");
  // Deflate compresses the whole data set, not the pixel data alone.
  const bool deflated = uid == "1.2.840.10008.1.2.1.99";
  if (!deflated && !has_sequence_delimiter(bytes))
    throw InputError(source + ": the compressed pixel data has no sequence delimiter (cut short, or not encapsulated; transfer syntax " +
                     syntax + ")");
  QuietStandardStreams quiet;
  ThirdPartyLeaksIgnored gdcm_leaks;
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  gdcm::ImageReader reader;
  reader.SetStream(in);
  if (!reader.Read()) throw InputError(source + ": GDCM could not read this " + syntax + " file");
  gdcm::ImageChangeTransferSyntax change;
  change.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  change.SetInput(reader.GetImage());
  if (!change.Change()) throw InputError(source + ": GDCM could not decompress its pixel data (transfer syntax " + syntax + ")");
  gdcm::ImageWriter writer;
  writer.SetImage(change.GetOutput());
  writer.SetFile(reader.GetFile());
  std::ostringstream out;
  writer.SetStream(out);
  if (!writer.Write()) throw InputError(source + ": GDCM could not rewrite the decompressed file (transfer syntax " + syntax + ")");
  const std::string decoded = out.str();
  return std::vector<std::uint8_t>(decoded.begin(), decoded.end());
}

}  // namespace isomesh::detail
