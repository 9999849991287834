// BM_Cycle/dconnector_9pin: the whole control cycle of the DE-9 skill (read, sensing chain,
// skill step with its accommodation, supervisor, write) and the trace recorder's push, on
// sensing recorded from the simulated cell: the physics is excluded. The recording is one live
// run with goal detection off (the search, the insertion and 20 s of dithering on the seated
// plug, ~34,000 cycles); the skill is rebuilt (untimed) whenever it ends, until 1,000,000 cycles
// have been timed one by one with the steady clock. User counters:
//   p50_us, p999_us, max_us  per cycle (the clock's own cost removed)
//   allocs                   heap allocations on the cycle's thread during the timed cycles
//   cycles, running          timed cycles, and those in which the skill stepped (not taring)
//   episodes                 skill runs on the recording
//   sched_fifo, memory_locked 1 when the timed thread ran at SCHED_FIFO 80 with its memory
//                            locked, as the real-time runner runs the cycle (when permitted)
// Goal (issue 6): p999 <= 10 us, max <= 50 us, no allocation. The writer thread formats the
// rows on the other core meanwhile, as in a real run; without SCHED_FIFO, on a shared machine,
// max_us shows the scheduler's noise (a preempted cycle), not the code.
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <vector>

#include "sim/recorded_sensing.h"
#include "smp/control/cycle.h"
#include "smp/sim/cell.h"
#include "smp/sim/world_file.h"
#include "smp/skill/loader.h"
#include "smp/trace/trace_recorder.h"
#include "support/alloc_counter.h"

namespace smp::sim {
namespace {

using Clock = std::chrono::steady_clock;

struct Setup {
  skill::SkillDefinition skill;
  WorldConfig world;
  test::Recording recording;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    const std::string root = SMP_SOURCE_DIR;
    skill::SkillLoad skill = skill::load_skill_file(root + "/skills/dconnector_9pin.yaml",
                                                    {{"goal_detection", "false"}});
    WorldLoad world = load_world_file(root + "/worlds/dconnector_9pin.yaml");
    if (!skill.skill || !world.world) throw std::runtime_error(skill.diagnostics.text() + world.diagnostics.text());
    out.skill = *skill.skill;
    out.world = *world.world;
    Cell cell(out.world);
    test::RecordingRobot robot(cell, out.recording, 60'000);
    skill::SensingChain sensing(out.skill.sensing);
    skill::SkillMachine machine(out.skill);
    ControlCycle cycle(robot, sensing, machine, 2.0, out.world.supervisor);
    while (!cycle.ended() && cycle.time() < 60.0) {
      cycle.step();
      robot.advance(out.skill.control_period);
    }
    return out;
  }();
  return s;
}

// As RealtimeRunner does for the cycle's thread: SCHED_FIFO 80 and locked memory, when permitted.
// Undone by the destructor.
struct RealtimeScope {
  bool fifo = false, locked = false;
  int old_policy = SCHED_OTHER;
  sched_param old_param{};
  RealtimeScope() {
    pthread_getschedparam(pthread_self(), &old_policy, &old_param);
    sched_param p{};
    p.sched_priority = 80;
    fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  }
  ~RealtimeScope() {
    if (locked) munlockall();
    if (fifo) pthread_setschedparam(pthread_self(), old_policy, &old_param);
  }
};

void BM_Cycle(benchmark::State& state) {
  const Setup& s = setup();
  const RealtimeScope realtime;
  constexpr std::size_t kCycles = 1'000'000;
  std::vector<double> ns;
  ns.reserve(kCycles);
  double overhead = 0.0;  // ns, the median cost of reading the clock twice
  {
    std::vector<double> empty(1001);
    for (double& e : empty) {
      const auto a = Clock::now();
      const auto b = Clock::now();
      e = std::chrono::duration<double, std::nano>(b - a).count();
    }
    std::nth_element(empty.begin(), empty.begin() + 500, empty.end());
    overhead = empty[500];
  }
  const std::string trace = (std::filesystem::temp_directory_path() / "smp_bench_cycle_trace.csv").string();
  std::size_t allocations = 0, episodes = 0, running = 0;
  for (auto _ : state) {
    ns.clear();
    allocations = episodes = running = 0;
    while (ns.size() < kCycles) {  // one episode: a fresh skill on the recording
      test::ReplayRobot robot(s.recording);
      skill::SensingChain sensing(s.skill.sensing);
      skill::SkillMachine machine(s.skill);
      ControlCycle cycle(robot, sensing, machine, 2.0, s.world.supervisor);
      TraceRecorder recorder(trace, machine);
      const smp::test::AllocationScope scope;
      while (!cycle.ended() && !robot.exhausted() && ns.size() < kCycles) {
        const auto a = Clock::now();
        cycle.step();
        recorder.record(cycle);
        const auto b = Clock::now();
        running += cycle.phase() == CyclePhase::kRunning ? 1 : 0;
        ns.push_back(std::max(0.0, std::chrono::duration<double, std::nano>(b - a).count() - overhead));
        robot.advance(s.skill.control_period);
      }
      allocations += scope.allocations();
      ++episodes;
    }
  }
  std::filesystem::remove(trace);
  const auto at = [&](double q) {
    const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(ns.size() - 1));
    std::nth_element(ns.begin(), ns.begin() + k, ns.end());
    return ns[static_cast<std::size_t>(k)] * 1e-3;
  };
  state.counters["p50_us"] = at(0.5);
  state.counters["p999_us"] = at(0.999);
  state.counters["max_us"] = *std::max_element(ns.begin(), ns.end()) * 1e-3;
  state.counters["allocs"] = static_cast<double>(allocations);
  state.counters["cycles"] = static_cast<double>(ns.size());
  state.counters["episodes"] = static_cast<double>(episodes);        // skill runs on the recording
  state.counters["running"] = static_cast<double>(running);          // cycles the skill stepped in
  state.counters["sched_fifo"] = realtime.fifo ? 1 : 0;
  state.counters["memory_locked"] = realtime.locked ? 1 : 0;
}
BENCHMARK(BM_Cycle)->Name("BM_Cycle/dconnector_9pin")->Iterations(1)->Unit(benchmark::kMillisecond);

// The platform's floor under BM_Cycle: the same 1,000,000 timed windows, at the same priority,
// with nothing in them but a 300 ns spin (about the cycle's median). Its max_us is what the
// machine (scheduler, hypervisor, interrupts) adds to any cycle; BM_Cycle's max beyond it is
// the code's.
void BM_CycleFloor(benchmark::State& state) {
  const RealtimeScope realtime;
  constexpr std::size_t kCycles = 1'000'000;
  std::vector<double> ns(kCycles);
  for (auto _ : state) {
    for (double& n : ns) {
      const auto a = Clock::now();
      while (Clock::now() - a < std::chrono::nanoseconds(300)) {
      }
      n = std::chrono::duration<double, std::nano>(Clock::now() - a).count();
    }
  }
  std::sort(ns.begin(), ns.end());
  state.counters["p50_us"] = ns[kCycles / 2] * 1e-3;
  state.counters["p999_us"] = ns[kCycles * 999 / 1000] * 1e-3;
  state.counters["max_us"] = ns.back() * 1e-3;
  state.counters["sched_fifo"] = realtime.fifo ? 1 : 0;
}
BENCHMARK(BM_CycleFloor)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace smp::sim
