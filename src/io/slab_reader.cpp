// Slab readers over a file's SamplePlace: raw bytes read from their offset
// in order, or a gzip stream inflated front to back, decoded by the same
// SampleStream as the whole-volume readers.
#include "isomesh/io/slab_reader.h"

#include "isomesh/core/error.h"
#include "isomesh/io/world_frame.h"
#include "sample_decoding.h"
#include "volume_file.h"
#include "volume_formats.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

namespace isomesh {
namespace fs = std::filesystem;
namespace {

class PlaceReader final : public SlabReader {
 public:
  PlaceReader(detail::SamplePlace place, GridGeometry world) : place_(std::move(place)) {
    geometry_ = world;
    in_.open(place_.file, std::ios::binary);
    if (!in_) detail::fail(place_.file, "cannot open (" + std::generic_category().message(errno) + ")");
    in_.seekg(std::streamoff(place_.offset));
    if (!in_) detail::fail(place_.file, "cannot seek to the samples at byte " + std::to_string(place_.offset));
    if (place_.gzip && inflateInit2(&z_, 15 + 32) != Z_OK) detail::fail(place_.file, "zlib could not start inflating");
    inflating_ = place_.gzip;
    skip_ = place_.skip_inflated;
  }
  ~PlaceReader() override {
    if (inflating_) inflateEnd(&z_);
  }

  SampleVolume next_layers(Index layers) override {
    layers = std::min(layers, geometry_.nz() - next_);
    GridGeometry g = place_.geometry;
    g.dims[2] = layers;
    SampleVolume piece = detail::allocate_samples(g, place_.type, place_.slope, place_.intercept, place_.file);
    detail::SampleStream stream(place_.type, place_.swap, place_.slope, place_.intercept, piece);
    if (piece.size() > 0) (place_.gzip ? inflate_into(stream) : read_into(stream));
    next_ += layers;
    return piece;
  }

  void skip_layers(Index layers) override {
    layers = std::min(layers, geometry_.nz() - next_);
    if (place_.gzip) {
      const Index kChunk = 16;
      for (Index done = 0; done < layers; done += kChunk) (void)next_layers(std::min(kChunk, layers - done));
      return;
    }
    const std::uint64_t bytes = std::uint64_t(layers) * std::uint64_t(geometry_.nx() * geometry_.ny()) * element_bytes(place_.type);
    in_.seekg(std::streamoff(bytes), std::ios::cur);
    if (!in_) detail::fail(place_.file, "cannot seek to layer " + std::to_string(next_ + layers));
    next_ += layers;
  }

  std::uint64_t bytes_read() const override { return bytes_; }
  std::size_t sample_bytes() const override { return element_bytes(place_.type); }

 private:
  void read_into(detail::SampleStream& stream) {
    std::vector<char> chunk(std::size_t(1) << 20);
    while (!stream.done()) {
      in_.read(chunk.data(), std::streamsize(chunk.size()));
      const auto got = std::size_t(in_.gcount());
      if (got == 0) detail::fail(place_.file, "the samples end early (the file changed while it was read?)");
      const std::size_t taken = stream.feed(reinterpret_cast<const unsigned char*>(chunk.data()), got);
      bytes_ += taken;
      // Bytes read past this piece's samples belong to the next one.
      if (taken < got) {
        in_.clear();
        in_.seekg(-std::streamoff(got - taken), std::ios::cur);
      }
    }
  }

  void inflate_into(detail::SampleStream& stream) {
    std::vector<unsigned char> out(std::size_t(1) << 20);
    while (!stream.done()) {
      // Inflated bytes left from the last piece come first.
      if (held_ < held_end_) {
        const std::size_t taken = stream.feed(held_buffer_.data() + held_, held_end_ - held_);
        held_ += taken;
        continue;
      }
      if (z_.avail_in == 0) {
        in_.read(reinterpret_cast<char*>(input_.data()), std::streamsize(input_.size()));
        const auto got = std::size_t(in_.gcount());
        if (got == 0) detail::fail(place_.file, "corrupt gzip data (the stream ends before the samples do)");
        z_.next_in = input_.data();
        z_.avail_in = uInt(got);
        bytes_ += got;
      }
      z_.next_out = out.data();
      z_.avail_out = uInt(out.size());
      const int status = inflate(&z_, Z_NO_FLUSH);
      if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR)
        detail::fail(place_.file, std::string("corrupt gzip data (") + (z_.msg ? z_.msg : "inflate failed") + ")");
      std::size_t made = out.size() - z_.avail_out;
      const unsigned char* p = out.data();
      if (skip_ > 0) {
        const auto k = std::size_t(std::min<std::uint64_t>(skip_, made));
        skip_ -= k;
        p += k;
        made -= k;
      }
      const std::size_t taken = stream.feed(p, made);
      if (taken < made) {
        held_buffer_.assign(p + taken, p + made);
        held_ = 0;
        held_end_ = held_buffer_.size();
      }
      if (status == Z_STREAM_END && !stream.done() && held_ >= held_end_)
        detail::fail(place_.file, "corrupt gzip data (the stream ends before the samples do)");
    }
  }

  detail::SamplePlace place_;
  std::ifstream in_;
  z_stream z_{};
  bool inflating_ = false;
  std::uint64_t skip_ = 0;
  std::vector<unsigned char> input_ = std::vector<unsigned char>(std::size_t(1) << 20);
  std::vector<unsigned char> held_buffer_;
  std::size_t held_ = 0, held_end_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace

std::unique_ptr<SlabReader> SlabReader::open(const fs::path& path, const ReadOptions& options, VolumeInfo* info) {
  VolumeInfo local;
  VolumeInfo& out = info ? *info : local;
  std::optional<detail::SamplePlace> place;
  if (options.raw) {
    place = detail::raw_sample_place(path, *options.raw, out);
  } else {
    const std::string ext = volume_file_extension(path);
    if (ext == ".nrrd" || ext == ".nhdr") place = detail::nrrd_sample_place(path, out);
    else if (ext == ".nii" || ext == ".nii.gz") place = detail::nifti_sample_place(path, out);
    else if (ext == ".mha" || ext == ".mhd") place = detail::metaimage_sample_place(path, out);
    else return nullptr;
  }
  if (!place) return nullptr;
  // The world frame as read_volume_samples chooses it.
  const GridGeometry world = in_frame(place->geometry, out.file_frame, options.frame, out.frame, path);
  return std::make_unique<PlaceReader>(std::move(*place), world);
}

}  // namespace isomesh
