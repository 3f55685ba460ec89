target_sources(trajlab_core PRIVATE cost_formula.cpp method_cost.cpp planner_counted.cpp
                                    cost_table.cpp)
