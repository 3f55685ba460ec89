target_sources(trajlab_core PRIVATE trajectory.cpp)
