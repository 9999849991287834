// run_at_fifo: a running std::thread moved to SCHED_FIFO, or left as it is.
#include "smp/control/fifo_thread.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cerrno>
#include <future>
#include <thread>

namespace smp {
namespace {

// A thread that blocks until `go` (a spinning thread at SCHED_FIFO would starve the test's own),
// then records its own policy and priority.
struct Probe {
  std::promise<void> go;
  std::shared_future<void> started = go.get_future().share();
  std::atomic<int> policy{-1}, priority{-1};
  std::thread thread{[this] {
    started.wait();
    sched_param param{};
    int p = 0;
    pthread_getschedparam(pthread_self(), &p, &param);
    policy.store(p);
    priority.store(param.sched_priority);
  }};
  void finish() {
    go.set_value();
    thread.join();
  }
};

TEST(RunAtFifo, MovesARunningThreadToTheFifoPriorityWhereGranted) {
  Probe probe;
  const int refused = run_at_fifo(probe.thread, 42);
  probe.finish();
  if (refused != 0) GTEST_SKIP() << "SCHED_FIFO refused here (" << refused << ")";
  EXPECT_EQ(probe.policy.load(), SCHED_FIFO);
  EXPECT_EQ(probe.priority.load(), 42);
}

TEST(RunAtFifo, PriorityZeroLeavesTheThreadAtNormalPriority) {
  Probe probe;
  EXPECT_EQ(run_at_fifo(probe.thread, 0), 0);
  probe.finish();
  EXPECT_EQ(probe.policy.load(), SCHED_OTHER);
}

TEST(RunAtFifo, APriorityOutsideTheRangeIsRefused) {
  Probe probe;
  EXPECT_NE(run_at_fifo(probe.thread, 100), 0);  // SCHED_FIFO's range is 1-99
  probe.finish();
  EXPECT_EQ(probe.policy.load(), SCHED_OTHER);
}

TEST(FifoRefusedText, NamesThePriorityTheReasonWhatRunsSlowerAndHowToGrantIt) {
  const std::string text = fifo_refused_text(85, EPERM, "the state thread runs at normal priority");
  EXPECT_NE(text.find("SCHED_FIFO priority 85 refused (Operation not permitted)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("the state thread runs at normal priority"), std::string::npos) << text;
  EXPECT_NE(text.find("'<user> - rtprio 85'"), std::string::npos) << text;
}

}  // namespace
}  // namespace smp
