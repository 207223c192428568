# The hardware abstraction layer: plain libraries, no middleware.
add_subdirectory(can)
add_subdirectory(devices)
add_subdirectory(gate)
add_subdirectory(component)
