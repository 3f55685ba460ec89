target_sources(trajlab_core PRIVATE plan_result.cpp online_scenario.cpp compare.cpp stream_plan.cpp knots_for_accuracy.cpp)
