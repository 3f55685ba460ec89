target_sources(trajlab_core PRIVATE number_text.cpp finite_values.cpp trajectory_file.cpp
                                    streamed_csv.cpp comparison_file.cpp tick_file.cpp
                                    text_table.cpp comparison_markdown.cpp export_meta.cpp)
