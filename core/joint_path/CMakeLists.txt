target_sources(trajlab_core PRIVATE joint_path.cpp)
