# The component model and its vendor-neutral parts (lock-step binding, real-time loop,
# executor, QoS table). The Fast DDS binding is its own library under fastdds/.
add_library(activedoor_runtime STATIC
  src/clock_sync.cc
  src/component.cc
  src/executor.cc
  src/health_reporter.cc
  src/lockstep.cc
  src/logger.cc
  src/loop_delivery.cc
  src/parameter.cc
  src/qos.cc
  src/realtime_loop.cc
  src/shared_clock.cc
)
target_include_directories(activedoor_runtime PUBLIC include)
target_link_libraries(activedoor_runtime PUBLIC activedoor_msgs Threads::Threads PRIVATE activedoor_config)
activedoor_warnings(activedoor_runtime)

add_subdirectory(config)
add_subdirectory(fastdds)
