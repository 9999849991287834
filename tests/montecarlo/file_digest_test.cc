// montecarlo::sha256_hex, file_sha256 and build_id: what shard.json records of a shard's run.
#include "smp/montecarlo/file_digest.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "smp/montecarlo/build_id.h"
#include "smp/version.h"

namespace smp::montecarlo {
namespace {

TEST(FileDigest, Sha256OfTextsIsTheStandardsTestVectors) {
  // FIPS 180-2, appendix B.1 and B.2, and the empty message.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(FileDigest, AFilesDigestIsItsBytesAndNothingWhenItCannotBeRead) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / fmt::format("smp_file_digest_{}.bin", ::getpid());
  const std::string bytes("with a\0zero byte\r\n", 18);  // read as bytes, not as text
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(file_sha256(path.string()), sha256_hex(bytes));
  std::filesystem::remove(path);
  EXPECT_EQ(file_sha256(path.string()), std::nullopt);
}

TEST(FileDigest, TheBuildIdIsTheVersionAndTheExecutablesHash) {
  const std::string& id = build_id();
  const std::string version(smp::version());
  ASSERT_EQ(id.substr(0, version.size()), version);
  ASSERT_EQ(id.size(), version.size() + 17) << id;  // "+" and 16 hex digits
  EXPECT_EQ(id[version.size()], '+');
  EXPECT_EQ(id.find_first_not_of("0123456789abcdef", version.size() + 1), std::string::npos) << id;
  EXPECT_EQ(&build_id(), &id);  // computed once
}

}  // namespace
}  // namespace smp::montecarlo
