#include "smp/montecarlo/file_digest.h"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <stdexcept>

#include "smp/files/read_file.h"

namespace smp::montecarlo {

std::string sha256_hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  std::string out;
  for (unsigned int i = 0; i < size; ++i) out += fmt::format("{:02x}", digest[i]);
  return out;
}

std::optional<std::string> file_sha256(const std::string& path) {
  constexpr std::uintmax_t kMaxDigestedBytes = std::uintmax_t{4} << 30;  // (an executable)
  try {
    return sha256_hex(files::read_regular_file(path, kMaxDigestedBytes, "a file to digest"));
  } catch (const files::ReadError&) {
    return std::nullopt;
  }
}

}  // namespace smp::montecarlo
