#pragma once
// SHA-256 digests (OpenSSL's libcrypto) of what a sweep shard ran: the sweep, skill and world
// files' bytes, and the build of the smp executable itself, recorded in shard.json so that
// `smp sweep merge` refuses shards that did not run the same thing (docs/scale-out.md).
#include <optional>
#include <string>
#include <string_view>

namespace smp::cli {

std::string sha256_hex(std::string_view bytes);  // 64 lowercase hex digits
// The file's bytes' digest; nothing when it cannot be read.
std::optional<std::string> file_sha256(const std::string& path);
// "0.1.0+<the first 16 hex digits of this executable's GNU build ID>" (the linker's hash of its
// contents; without one, of the executable's SHA-256): the build that runs, computed once.
const std::string& build_id();

}  // namespace smp::cli
