#pragma once
// Where the writers put their bytes: a file (OutputFile) or memory
// (StringSink), so that every format is written and tested the same way.
#include <cstddef>
#include <string>
#include <string_view>

namespace isomesh {

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  // Throws WriteError if the bytes cannot be written.
  virtual void write(const void* data, std::size_t size) = 0;
  void write(std::string_view s) { write(s.data(), s.size()); }
};

class StringSink final : public ByteSink {
 public:
  using ByteSink::write;
  void write(const void* data, std::size_t size) override { bytes_.append(static_cast<const char*>(data), size); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

}  // namespace isomesh
