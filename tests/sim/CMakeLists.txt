trajlab_gtest(sim_tests sim_model_test.cpp sim_scenario_test.cpp servo_simulation_test.cpp
              simulate_cli_test.cpp executed_simulation_test.cpp)
target_link_libraries(sim_tests PRIVATE trajlab_cli nlohmann_json::nlohmann_json)
target_link_libraries(sim_tests PRIVATE trajlab_sim)
