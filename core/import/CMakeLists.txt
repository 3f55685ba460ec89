target_sources(trajlab_core PRIVATE drawing.cpp)
