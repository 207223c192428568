# The configuration layer every YAML reader of the product stands on (deployments, QoS
# profiles, scenarios, plant parameter files): one document model with source lines, one error
# format ("file:line: key: value: why"), duplicate keys refused, unknown keys named with the
# known ones, and every number read against its unit and physical range. No middleware: the
# simulator links it without the rest of the runtime.
add_library(activedoor_config STATIC
  src/document.cc
  src/node.cc
  src/problems.cc
  src/quantity.cc
)
# result.h (Status, Expected) is header-only and lives with the runtime.
target_include_directories(activedoor_config PUBLIC include ${CMAKE_CURRENT_LIST_DIR}/../include)
target_link_libraries(activedoor_config PRIVATE yaml-cpp)
target_compile_features(activedoor_config PUBLIC cxx_std_20)
activedoor_warnings(activedoor_config)
