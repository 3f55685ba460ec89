target_sources(trajlab_core PRIVATE scenario.cpp scenario_file.cpp strict_json.cpp)
