# The hardware abstraction layer: plain libraries, no middleware.
add_subdirectory(can)
# activedoor_door_codec: typed codecs of every door.dbc message, generated at build time
# (activedoor/can/door_codec.h, namespace activedoor::can::door).
activedoor_dbc_codec(activedoor_door_codec DBC door.dbc NAME hal/door.dbc
                     NAMESPACE activedoor::can::door STEM activedoor/can/door_codec)
add_subdirectory(devices)
add_subdirectory(gate)
add_subdirectory(component)
