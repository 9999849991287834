#pragma once
// Events primitives raise and the skill's state machine listens to. Each event is raised at most
// once per activation: in the one step where its condition first holds (a condition that already
// holds at activation raises it in the first step), never again until reset() re-arms it.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smp {

enum class Event : std::uint8_t {
  kContact,      // a guarded move or sweep acquired contact (debounced force over threshold)
  kContactLost,  // moved farther than the set distance in the stick direction after contact
  kGoal,         // an active-sensing primitive recognised its constraint (correlation crossing)
  kTimeout,      // a time limit ran out
  kLimit,        // a force, torque, distance or radius limit was reached
  kOverForce,    // fault: force above the primitive's safety maximum
  kNoContact,    // fault: travelled the maximum distance without finding contact
  kCount,
};

std::string_view event_name(Event e) noexcept;  // "contact", "contact_lost", ...
bool is_fault(Event e) noexcept;                // true for kOverForce, kNoContact
std::optional<Event> event_from_name(std::string_view name) noexcept;  // "contact" -> kContact

// A small set of events, one bit each.
class EventSet {
 public:
  constexpr EventSet() = default;
  constexpr EventSet(std::initializer_list<Event> events) {
    for (Event e : events) insert(e);
  }
  constexpr void insert(Event e) noexcept { bits_ |= bit(e); }
  constexpr void insert_all(EventSet other) noexcept { bits_ |= other.bits_; }
  constexpr bool contains(Event e) const noexcept { return (bits_ & bit(e)) != 0; }
  constexpr bool empty() const noexcept { return bits_ == 0; }
  constexpr void clear() noexcept { bits_ = 0; }
  constexpr std::uint32_t bits() const noexcept { return bits_; }
  constexpr bool operator==(const EventSet&) const = default;

 private:
  static constexpr std::uint32_t bit(Event e) { return 1u << static_cast<unsigned>(e); }
  std::uint32_t bits_ = 0;
};

// The names of the events in a set, in enum order (setup and reports only).
std::vector<std::string> event_names(const EventSet& events);

}  // namespace smp
