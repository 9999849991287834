#pragma once
// One RTDE client's connection: requests read and answered on the connection's thread, data
// packages streamed by a sender thread of the session's own while the client has started them.
// Replies and data packages go out whole, one at a time (one write lock).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "smp/ursim/controller.h"
#include "smp/ursim/rtde_recipe.h"
#include "smp/ursim/rtde_server.h"

namespace smp::ursim {

class RtdeSession {
 public:
  RtdeSession(const Connection& connection, Controller& controller, InputClaims& claims,
              const rtde::ControllerVersion& version, const Log& log, std::uint64_t client);
  ~RtdeSession();  // stops the sender, releases the client's inputs
  void run();      // until the client disconnects or the server stops

 private:
  void handle(rtde::PackageType type, std::span<const std::uint8_t> payload);
  void setup_outputs(std::span<const std::uint8_t> payload);
  void setup_inputs(std::span<const std::uint8_t> payload);
  void data_package(std::span<const std::uint8_t> payload);
  void send_loop() noexcept;
  bool send_locked(std::size_t size) noexcept;  // reply_ buffer; write_mutex_ held
  bool reply(std::size_t size);
  void text(std::string_view message, rtde::TextLevel level);
  void log(std::string_view line) const;

  const Connection& connection_;
  Controller& controller_;
  InputClaims& claims_;
  rtde::ControllerVersion version_;
  const Log& log_;
  std::uint64_t client_;

  std::vector<std::uint8_t> in_;     // one received package
  std::vector<std::uint8_t> reply_;  // one reply
  std::vector<std::uint8_t> data_;   // one data package (the sender's)

  std::mutex write_mutex_;  // guards the socket's writes, started_, output_
  std::condition_variable start_cv_;
  bool started_ = false;
  std::uint64_t starts_ = 0;  // starts accepted so far
  rtde::OutputRecipe output_;
  std::uint8_t next_output_id_ = 1;
  std::vector<rtde::InputRecipe> inputs_;  // id i + 1 at i
  std::atomic<bool> closing_{false};
  RtdeShaper shaper_;  // the sender's
  std::thread sender_;
};

}  // namespace smp::ursim
