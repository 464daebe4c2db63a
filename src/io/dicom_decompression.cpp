#include "dicom_decompression.h"

#include "dicom_parser.h"

#include "isomesh/core/error.h"

#include <gdcmImageReader.h>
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

// GDCM 3.0 leaks when a codec fails on damaged data: the PVRG fallback for lossless JPEG never frees the names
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

std::vector<std::uint8_t> decode_encapsulated_pixels(const std::vector<std::uint8_t>& bytes, const DicomSlice& header,
                                                     const std::string& source) {
  // GDCM's own messages would go to stderr: the failures are told below, in one line.
  gdcm::Trace::SetWarning(false);
  gdcm::Trace::SetError(false);
  gdcm::Trace::SetDebug(false);
  const std::string& uid = header.transfer_syntax;
  const std::string syntax = transfer_syntax_name(uid) + (transfer_syntax_name(uid) == uid ? "" : " (" + uid + ")");
  if (gdcm::TransferSyntax::GetTSType(uid.c_str()) == gdcm::TransferSyntax::TS_END)
    throw InputError(source + ": unsupported transfer syntax " + (syntax == uid ? "'" + uid + "'" : syntax) +
                     " (neither uncompressed nor one GDCM decodes)");
  if (!has_sequence_delimiter(bytes))
    throw InputError(source + ": the compressed pixel data has no sequence delimiter (cut short, or not encapsulated; transfer syntax " +
                     syntax + ")");
  QuietStandardStreams quiet;
  [[maybe_unused]] ThirdPartyLeaksIgnored gdcm_leaks;
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  gdcm::ImageReader reader;
  reader.SetStream(in);
  if (!reader.Read()) throw InputError(source + ": GDCM could not read this " + syntax + " file");
  const gdcm::Image& image = reader.GetImage();
  // The samples must be laid out as the header (read by isomesh's parser) says.
  const gdcm::PixelFormat& format = image.GetPixelFormat();
  if (format.GetBitsAllocated() != header.bits_allocated || format.GetSamplesPerPixel() != header.samples_per_pixel)
    throw InputError(source + ": GDCM decodes " + std::to_string(format.GetBitsAllocated()) + "-bit samples where the header has " +
                     std::to_string(header.bits_allocated) + " (transfer syntax " + syntax + ")");
  std::vector<std::uint8_t> pixels(image.GetBufferLength());
  if (pixels.size() != header.all_frame_bytes())
    throw InputError(source + ": GDCM decodes " + std::to_string(pixels.size()) + " bytes of pixel data where the header's " +
                     std::to_string(header.number_of_frames) + " frames of " + std::to_string(header.rows) + " x " +
                     std::to_string(header.columns) + " samples need " + std::to_string(header.all_frame_bytes()) +
                     " (transfer syntax " + syntax + ")");
  if (!image.GetBuffer(reinterpret_cast<char*>(pixels.data())))
    throw InputError(source + ": GDCM could not decompress its pixel data (transfer syntax " + syntax + ")");
  return pixels;
}

}  // namespace isomesh::detail
