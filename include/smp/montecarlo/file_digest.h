#pragma once
// SHA-256 digests (OpenSSL's libcrypto) of what a sweep shard ran: the sweep, skill and world
// files' texts, recorded in shard.json so that `smp sweep merge` refuses shards that did not run
// the same thing (docs/scale-out.md). Setup and reporting code.
#include <optional>
#include <string>
#include <string_view>

namespace smp::montecarlo {

// The bytes' SHA-256, 64 lowercase hex digits. @throw std::runtime_error if OpenSSL fails.
std::string sha256_hex(std::string_view bytes);
// The file's bytes' SHA-256; nothing when it cannot be read.
std::optional<std::string> file_sha256(const std::string& path);

}  // namespace smp::montecarlo
