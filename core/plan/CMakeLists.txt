target_sources(trajlab_core PRIVATE method.cpp blend_alpha.cpp planner_double.cpp)
