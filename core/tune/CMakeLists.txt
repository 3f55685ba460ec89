target_sources(trajlab_core PRIVATE metric_path.cpp swept_key.cpp value_rows.cpp sweep.cpp
                                    optimize.cpp knots_needed.cpp tune_work.cpp)
