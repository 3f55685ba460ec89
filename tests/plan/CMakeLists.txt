trajlab_gtest(plan_tests method_test.cpp method_descriptor_test.cpp planner_properties_test.cpp planner_values_test.cpp
  online_test.cpp trajectory_test.cpp)
