#pragma once
// ATI's RDT ("Raw Data Transfer") protocol of the Net F/T and Axia80 sensors, as their manual
// (ATI 9620-05-NET FT, "UDP Interface Using RDT") gives it: UDP, port 49152, every field in
// network byte order.
//  - A request, 8 bytes: uint16 command_header 0x1234, uint16 command, uint32 sample_count
//    (0: stream until told to stop). Commands: 0x0000 stop streaming, 0x0002 start real-time
//    streaming, 0x0042 set the software bias.
//  - A record, 36 bytes: uint32 rdt_sequence (one more per record sent), uint32 ft_sequence (one
//    more per sample the sensor took), uint32 status (0: healthy; bit 31 and others: errors),
//    then int32 Fx Fy Fz Tx Ty Tz in counts: force / counts_per_force (N), torque /
//    counts_per_torque (N m), in the sensor's frame about its origin.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace smp::ur::netft {

inline constexpr std::uint16_t kDefaultPort = 49152;
inline constexpr std::uint16_t kCommandHeader = 0x1234;
inline constexpr std::uint16_t kStopStreaming = 0x0000;
inline constexpr std::uint16_t kStartStreaming = 0x0002;
inline constexpr std::uint16_t kSetSoftwareBias = 0x0042;
inline constexpr std::size_t kRequestSize = 8;
inline constexpr std::size_t kRecordSize = 36;

std::array<std::uint8_t, kRequestSize> request(std::uint16_t command,
                                               std::uint32_t sample_count = 0) noexcept;

struct Record {
  std::uint32_t rdt_sequence = 0;
  std::uint32_t ft_sequence = 0;
  std::uint32_t status = 0;
  std::array<std::int32_t, 6> counts{};  // Fx Fy Fz Tx Ty Tz
};

// A datagram as a record; nothing (and *why, naming its size) for one of another size. No
// allocation where why is null.
std::optional<Record> read_record(std::span<const std::uint8_t> datagram,
                                  std::string* why = nullptr);

}  // namespace smp::ur::netft
