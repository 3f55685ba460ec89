target_sources(trajlab_core PRIVATE metrics.cpp poly_extremes.cpp metrics_meter.cpp compute_metrics.cpp paper_table2.cpp
                                    metric_columns.cpp rate_limits.cpp
                                    piece_derivative.cpp limit_meter.cpp limit_fit.cpp)
