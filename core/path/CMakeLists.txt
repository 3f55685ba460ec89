target_sources(trajlab_core PRIVATE path.cpp path_piece.cpp)
