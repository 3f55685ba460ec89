target_sources(trajlab_core PRIVATE knot_set.cpp knot_stream.cpp desired_cursor.cpp)
