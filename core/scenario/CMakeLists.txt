target_sources(trajlab_core PRIVATE scenario.cpp scenario_file.cpp sim_checks.cpp strict_json.cpp
  view_state.cpp)
