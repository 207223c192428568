# Scenarios: YAML files (the thesis' benchmark scenes and more) and their loader.
add_library(activedoor_sim_scenarios STATIC src/scenario_loader.cc)
target_include_directories(activedoor_sim_scenarios PUBLIC include)
target_link_libraries(activedoor_sim_scenarios PUBLIC activedoor_sim_models activedoor_sim_user
                      PRIVATE activedoor_config)
activedoor_warnings(activedoor_sim_scenarios)
