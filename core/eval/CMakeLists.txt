target_sources(trajlab_core PRIVATE trajectory.cpp servo_sampler.cpp)
