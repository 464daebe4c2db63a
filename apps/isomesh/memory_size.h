#pragma once
// Sizes of memory on the command line ("2G", "512M", "1.5G", "100000000"),
// and what the machine has free.
#include <cstdint>
#include <optional>
#include <string>

namespace isomesh::cli {

// Bytes for "N", "NK", "NM", "NG", "NT" (powers of 1024, an optional "B" or
// "iB" after the letter, N a positive decimal); nullopt for anything else.
std::optional<std::uint64_t> parse_memory_size(const std::string& text);
// "1.5 GiB": the size for messages.
std::string memory_size_text(std::uint64_t bytes);
// MemAvailable from /proc/meminfo, or nullopt where the system does not say;
// ISOMESH_MEMORY_AVAILABLE (a size, as --memory-limit takes) in its place if set.
std::optional<std::uint64_t> available_memory();

}  // namespace isomesh::cli
