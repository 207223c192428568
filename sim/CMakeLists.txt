# Simulator: plant models, sensors, simulated user and scenarios (issue 4).
# Everything here is plain C++ on simulated time: no middleware, no clocks.

# runtime::Status / Expected<T> come from the header-only result.h; no link to the runtime.
set(ACTIVEDOOR_SIM_RESULT_INCLUDE ${CMAKE_CURRENT_LIST_DIR}/../components/runtime/include)
# The shipped parameter sets (params/) and scenarios (scenarios/*.yaml) are data: the
# libraries take their directories as arguments, nothing is compiled in.

add_subdirectory(models)
add_subdirectory(sensors)
add_subdirectory(user)
add_subdirectory(scenarios)
add_subdirectory(camera)
add_subdirectory(ecus)
add_subdirectory(runner)
