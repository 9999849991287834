#include "rtde_session.h"

#include <fmt/format.h>
#include <sys/socket.h>

#include <algorithm>
#include <cmath>

#include "smp/control/fifo_thread.h"

namespace smp::ursim {

using rtde::PackageType;
using rtde::TextLevel;

RtdeSession::RtdeSession(const Connection& connection, Controller& controller, InputClaims& claims,
                         const rtde::ControllerVersion& version, const Log& log,
                         std::uint64_t client)
    : connection_(connection),
      controller_(controller),
      claims_(claims),
      version_(version),
      log_(log),
      client_(client),
      in_(rtde::kMaxPackageSize),
      reply_(rtde::kMaxPackageSize),
      data_(rtde::kMaxPackageSize) {
  sender_ = std::thread([this] { send_loop(); });
  run_at_fifo(sender_, controller_.fifo_priority());  // refused: Controller::fifo_refused()
}

RtdeSession::~RtdeSession() {
  closing_ = true;
  start_cv_.notify_all();
  if (sender_.joinable()) sender_.join();
  claims_.release(client_);
}

void RtdeSession::run() {
  log(fmt::format("RTDE: {} connected", connection_.peer));
  while (!closing_ && !connection_.stopping()) {
    if (read_exact(connection_, std::span(in_).first(rtde::kHeaderSize), -1) != ReadResult::kOk) {
      break;
    }
    ByteReader header{std::span(in_).first(rtde::kHeaderSize)};
    const auto size = header.get<std::uint16_t>();
    const auto type = static_cast<PackageType>(header.get<std::uint8_t>());
    if (size < rtde::kHeaderSize) {
      log(fmt::format("RTDE: {} sent a package of size {} (< 3): closing", connection_.peer, size));
      break;
    }
    const auto payload = std::span(in_).subspan(rtde::kHeaderSize, size - rtde::kHeaderSize);
    if (!payload.empty() && read_exact(connection_, payload, -1) != ReadResult::kOk) break;
    handle(type, payload);
  }
  closing_ = true;
  log(fmt::format("RTDE: {} disconnected", connection_.peer));
}

void RtdeSession::handle(PackageType type, std::span<const std::uint8_t> payload) {
  ByteReader in(payload);
  switch (type) {
    case PackageType::kRequestProtocolVersion: {
      const auto version = in.get<std::uint16_t>();
      const bool accepted = in.ok() && version == rtde::kProtocolVersion;
      log(fmt::format("RTDE: {} requests protocol {}: {}", connection_.peer, version,
                      accepted ? "accepted" : "refused"));
      reply(rtde::write_protocol_version_reply(reply_, accepted));
      return;
    }
    case PackageType::kGetUrcontrolVersion:
      reply(rtde::write_urcontrol_version(reply_, version_));
      return;
    case PackageType::kTextMessage: {
      const auto length = in.get<std::uint8_t>();
      const auto message = in.get_text(length);
      const auto source_length = in.get<std::uint8_t>();
      const auto source = in.get_text(source_length);
      log(fmt::format("RTDE: {} says [{}] {}", connection_.peer, source, message));
      return;
    }
    case PackageType::kControlPackageSetupOutputs: setup_outputs(payload); return;
    case PackageType::kControlPackageSetupInputs: setup_inputs(payload); return;
    case PackageType::kControlPackageStart: {
      std::lock_guard lock(write_mutex_);
      const bool accepted = output_.id != 0;
      send_locked(rtde::write_accepted(reply_, PackageType::kControlPackageStart, accepted));
      started_ = accepted;
      if (accepted) ++starts_;
      start_cv_.notify_all();
      log(fmt::format("RTDE: {} start: {}", connection_.peer,
                      accepted ? "streaming" : "refused (no output recipe)"));
      return;
    }
    case PackageType::kControlPackagePause: {
      std::lock_guard lock(write_mutex_);
      started_ = false;
      send_locked(rtde::write_accepted(reply_, PackageType::kControlPackagePause, true));
      log(fmt::format("RTDE: {} pause", connection_.peer));
      return;
    }
    case PackageType::kDataPackage: data_package(payload); return;
  }
  text(fmt::format("unknown package type {}", static_cast<int>(type)), TextLevel::kError);
}

// Payload: double frequency (Hz), then the variable names, comma-separated.
void RtdeSession::setup_outputs(std::span<const std::uint8_t> payload) {
  ByteReader in(payload);
  const double frequency = in.get<double>();
  const std::string_view names = in.rest_as_text();
  std::lock_guard lock(write_mutex_);
  auto recipe = rtde::make_output_recipe(names, frequency, next_output_id_);
  const bool frequency_ok = in.ok() && frequency > 0.0 && frequency <= rtde::kMaxFrequency;
  if (!frequency_ok || started_) recipe.id = 0;
  log(fmt::format("RTDE: {} output recipe at {} Hz: {} -> {}{}", connection_.peer, frequency, names,
                  recipe.types,
                  started_        ? " (refused: streaming)"
                  : !frequency_ok ? " (refused: frequency not in (0, 500] Hz)"
                                  : ""));
  send_locked(rtde::write_setup_reply(reply_, PackageType::kControlPackageSetupOutputs, recipe.id,
                                      recipe.types));
  if (recipe.id != 0) {
    output_ = std::move(recipe);
    ++next_output_id_;
    if (next_output_id_ == 0) next_output_id_ = 1;
  }
}

// Payload: the variable names, comma-separated.
void RtdeSession::setup_inputs(std::span<const std::uint8_t> payload) {
  ByteReader in(payload);
  const std::string_view names = in.rest_as_text();
  const auto id = static_cast<std::uint8_t>(std::min<std::size_t>(inputs_.size() + 1, 255));
  auto recipe = rtde::make_input_recipe(
      names, id, [&](std::string_view name) { return claims_.held_by_other(name, client_); });
  if (inputs_.size() >= 255) recipe.id = 0;
  log(fmt::format("RTDE: {} input recipe {}: {} -> {}", connection_.peer, recipe.id, names,
                  recipe.types));
  if (recipe.id != 0) claims_.claim(recipe.names, client_);
  reply(rtde::write_setup_reply(reply_, PackageType::kControlPackageSetupInputs, recipe.id,
                                recipe.types));
  if (recipe.id != 0) inputs_.push_back(std::move(recipe));
}

// Payload: uint8 recipe id, then the recipe's values in order.
void RtdeSession::data_package(std::span<const std::uint8_t> payload) {
  if (payload.empty() || payload[0] == 0 || payload[0] > inputs_.size()) {
    text(fmt::format("data package for input recipe {}, which was not set up",
                     payload.empty() ? 0 : payload[0]),
         TextLevel::kError);
    return;
  }
  const rtde::InputRecipe& recipe = inputs_[payload[0] - 1];
  InputFrame frame;
  if (!rtde::read_data_package(payload.subspan(1), recipe, frame)) {
    text(fmt::format("data package of {} bytes for input recipe {}, which has {}",
                     payload.size() - 1, recipe.id, recipe.payload_size),
         TextLevel::kError);
    return;
  }
  controller_.write_inputs([&](ControllerInputs& inputs) { apply_input_frame(frame, inputs); });
}

// Streams the output recipe while started: a package every k controller cycles, k = 500 Hz /
// the recipe's frequency, rounded (at least k apart where the controller skipped a cycle).
// No allocation per package.
void RtdeSession::send_loop() noexcept {
  const std::uint64_t drops_at_start = controller_.rtde_drops();
  ControllerState state;
  std::uint64_t cycle = controller_.latest(state);
  std::uint64_t last_sent = 0;  // the cycle of the last package sent
  std::uint64_t every = 1;
  std::uint64_t seen_start = 0;
  while (!closing_) {
    {
      std::unique_lock lock(write_mutex_);
      start_cv_.wait_for(lock, std::chrono::milliseconds(50),
                         [&] { return started_ || closing_.load(); });
      if (!started_) continue;
      if (seen_start != starts_) {  // (re)started: the next cycle is the first package
        every = static_cast<std::uint64_t>(
            std::max(1.0, std::round(rtde::kMaxFrequency / output_.frequency)));
        cycle = controller_.latest(state);
        last_sent = 0;
        seen_start = starts_;
      }
    }
    const std::uint64_t next = controller_.wait_cycle(cycle, 0.05, state);
    if (controller_.rtde_drops() != drops_at_start) {  // an injected rtde_close
      closing_ = true;
      ::shutdown(connection_.fd, SHUT_RDWR);
      break;
    }
    if (next == cycle) continue;
    cycle = next;
    if (controller_.rtde_silent()) continue;  // an injected rtde_stop
    // Injected drops, repeats and delays (the emulator's own: a real controller has none).
    const ControllerState* sent = shaper_.shape(cycle, state, controller_.rtde_impairment());
    if (sent == nullptr) continue;
    if (last_sent != 0 && cycle - last_sent < every) continue;
    last_sent = cycle;
    std::lock_guard lock(write_mutex_);
    if (!started_) continue;
    const std::size_t size = rtde::write_data_package(data_, output_, *sent);
    if (size == 0 || !send_all(connection_, std::span(data_).first(size))) {
      closing_ = true;  // the client stopped reading: drop it, as the controller does
      ::shutdown(connection_.fd, SHUT_RDWR);
    }
  }
}

bool RtdeSession::send_locked(std::size_t size) noexcept {
  return size != 0 && send_all(connection_, std::span(reply_).first(size));
}

bool RtdeSession::reply(std::size_t size) {
  std::lock_guard lock(write_mutex_);
  return send_locked(size);
}

void RtdeSession::text(std::string_view message, TextLevel level) {
  log(fmt::format("RTDE: to {}: {}", connection_.peer, message));
  reply(rtde::write_text_message(reply_, message, "ursim", level));
}

void RtdeSession::log(std::string_view line) const {
  if (log_) log_(line);
}

}  // namespace smp::ursim
