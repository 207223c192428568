// The mutex every callback of a component runs under. It is a plain mutex that also knows
// whether the calling thread holds any component's mutex: a transport thread may then run a
// reader callback at once instead of posting it to the loop (loop_delivery.h), but only where
// that can neither wait nor re-enter a component. try_lock refuses on a thread that holds a
// component mutex already, so it never relocks its own (undefined for std::mutex) and never
// nests two components.
#pragma once

#include <mutex>

namespace activedoor::runtime {

class ComponentMutex {
 public:
  void lock() {
    mutex_.lock();
    ++held_on_this_thread_;
  }
  void unlock() {
    --held_on_this_thread_;
    mutex_.unlock();
  }
  bool try_lock() {
    if (held_on_this_thread_ > 0 || !mutex_.try_lock()) return false;
    ++held_on_this_thread_;
    return true;
  }

 private:
  std::mutex mutex_;
  static inline thread_local int held_on_this_thread_ = 0;
};

}  // namespace activedoor::runtime
