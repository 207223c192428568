# state_machine: the door's discrete state control (thesis 5.2.3.1, Tab. 5.4 / Fig. 5.17).
# activedoor_state_machine is the pure algorithm (transition table, signal derivation, mode
# outputs); activedoor_state_machine_component binds it to topics as "door.state_machine".
add_library(activedoor_state_machine STATIC
  src/door_mode_logic.cc
  src/door_state_machine.cc
  src/modes.cc
  src/signal_deriver.cc
  src/transition_table.cc
)
target_include_directories(activedoor_state_machine PUBLIC include)
target_link_libraries(activedoor_state_machine PUBLIC Eigen3::Eigen activedoor_door_model)
activedoor_warnings(activedoor_state_machine)

add_library(activedoor_state_machine_component STATIC
  src/door_state_machine_component.cc
  src/register.cc
)
target_include_directories(activedoor_state_machine_component PUBLIC include)
target_link_libraries(activedoor_state_machine_component PUBLIC activedoor_state_machine
                      activedoor_runtime)
activedoor_warnings(activedoor_state_machine_component)
