# activedoor_devices: typed codecs of the door's CAN devices (drive, sensor node, door lock, remote
# control buttons) on the codecs generated from hal/door.dbc. Plain C++: no middleware.
add_library(activedoor_devices STATIC
  src/codec_binding.cc
  src/door_lock.cc
  src/drive.cc
  src/protected_receiver.cc
  src/remote_control.cc
  src/sensor_node.cc
  src/ultrasonic.cc
)
target_include_directories(activedoor_devices PUBLIC include PRIVATE src)
target_link_libraries(activedoor_devices PUBLIC activedoor_can PRIVATE activedoor_door_codec)
activedoor_warnings(activedoor_devices)
