#include "smp/ur/netft_protocol.h"

#include <fmt/format.h>

namespace smp::ur::netft {
namespace {

std::uint32_t u32(const std::uint8_t* p) noexcept {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 |
         std::uint32_t{p[3]};
}

}  // namespace

std::array<std::uint8_t, kRequestSize> request(std::uint16_t command,
                                               std::uint32_t sample_count) noexcept {
  return {static_cast<std::uint8_t>(kCommandHeader >> 8),
          static_cast<std::uint8_t>(kCommandHeader & 0xff),
          static_cast<std::uint8_t>(command >> 8),
          static_cast<std::uint8_t>(command & 0xff),
          static_cast<std::uint8_t>(sample_count >> 24),
          static_cast<std::uint8_t>(sample_count >> 16),
          static_cast<std::uint8_t>(sample_count >> 8),
          static_cast<std::uint8_t>(sample_count)};
}

std::optional<Record> read_record(std::span<const std::uint8_t> datagram, std::string* why) {
  if (datagram.size() != kRecordSize) {
    if (why != nullptr)
      *why = fmt::format("a datagram of {} bytes, where an RDT record has {}", datagram.size(),
                         kRecordSize);
    return std::nullopt;
  }
  const std::uint8_t* p = datagram.data();
  Record r;
  r.rdt_sequence = u32(p);
  r.ft_sequence = u32(p + 4);
  r.status = u32(p + 8);
  for (std::size_t i = 0; i < 6; ++i)
    r.counts[i] = static_cast<std::int32_t>(u32(p + 12 + 4 * i));
  return r;
}

}  // namespace smp::ur::netft
