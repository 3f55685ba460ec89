target_sources(trajlab_core PRIVATE error.cpp file_io.cpp memory_policy.cpp message_text.cpp)
