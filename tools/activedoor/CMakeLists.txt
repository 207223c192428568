add_library(activedoor_deployment STATIC deployment.cc)
target_include_directories(activedoor_deployment PUBLIC .)
target_link_libraries(activedoor_deployment PUBLIC activedoor_runtime PRIVATE yaml-cpp)
activedoor_warnings(activedoor_deployment)

include(topic.cmake)

add_executable(activedoor main.cc launch.cc component_command.cc can_command.cc sim_command.cc)
target_link_libraries(activedoor PRIVATE activedoor_deployment activedoor_runtime_fastdds
                      activedoor_topic_command activedoor_demo activedoor_hal activedoor_sim_ecus activedoor_can
                      activedoor_sim_runner)
activedoor_warnings(activedoor)
target_compile_definitions(activedoor PRIVATE
  ACTIVEDOOR_DEFAULT_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc"
  ACTIVEDOOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
