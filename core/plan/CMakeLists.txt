target_sources(trajlab_core PRIVATE method_info.cpp planner_settings.cpp blend_alpha.cpp
               planner_double.cpp)
