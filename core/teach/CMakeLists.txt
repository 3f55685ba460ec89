target_sources(trajlab_core PRIVATE method_explanation.cpp math_markup.cpp lookahead_timeline.cpp guided_tour.cpp)
