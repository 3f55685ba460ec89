target_sources(trajlab_core PRIVATE error.cpp file_io.cpp last_resort.cpp live_temporaries.cpp
                                    memory_policy.cpp message_text.cpp)
