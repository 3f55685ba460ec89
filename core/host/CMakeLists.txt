target_sources(trajlab_core PRIVATE tick_stream.cpp stream_job.cpp host_session.cpp host_loop.cpp
                                    session_deadlines.cpp
                                    commanded_motion.cpp)
