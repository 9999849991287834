// A run or a sweep on its own thread while Python's main thread waits, so that Ctrl-C reaches
// it the way SIGINT reaches the CLI: through the library's stop flag.
#include <pthread.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <optional>
#include <thread>

#include "bindings.h"

namespace smp::python {

void run_interruptible(const std::function<void()>& work, volatile std::sig_atomic_t* stop) {
  std::exception_ptr failed;
  std::optional<py::error_already_set> interrupt;
  {
    py::gil_scoped_release release;
    std::atomic<bool> done{false};
    std::thread worker([&] {
      sigset_t all;  // signals go to Python's thread (and to the threads this one starts)
      sigfillset(&all);
      pthread_sigmask(SIG_BLOCK, &all, nullptr);
      try {
        work();
      } catch (...) {
        failed = std::current_exception();
      }
      done.store(true, std::memory_order_release);
    });
    while (!done.load(std::memory_order_acquire)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (interrupt) continue;  // asked to stop: the work finishes what is running
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {  // KeyboardInterrupt (or what a handler raised)
        interrupt.emplace();
        *stop = SIGINT;
      }
    }
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (failed) std::rethrow_exception(failed);
}

}  // namespace smp::python
