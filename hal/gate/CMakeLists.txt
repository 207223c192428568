# activedoor_gate: the last safety gate before the drives — which command the door mode lets
# through (CommandSelector), the latch on a lost command path (CommandPathLatch), the torque
# rules (SafetyGate), and ActuatorGate, which runs the three in order once per control cycle.
# Plain C++ on the message types: no middleware, no CAN.
add_library(activedoor_gate STATIC
  src/actuator_gate.cc
  src/command_path_latch.cc
  src/command_selector.cc
  src/safety_gate.cc
)
target_include_directories(activedoor_gate PUBLIC include)
target_link_libraries(activedoor_gate PUBLIC activedoor_msgs activedoor_can)
activedoor_warnings(activedoor_gate)
