target_sources(trajlab_core PRIVATE pulse_generator.cpp trajectory_task.cpp controller.cpp fault_injector.cpp
                                    controller_loop.cpp emulator_options.cpp)
