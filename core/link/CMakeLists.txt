target_sources(trajlab_core PRIVATE crc16.cpp wire_fields.cpp message_type.cpp frame.cpp messages.cpp
                                    pulse_quantizer.cpp pulse_limits.cpp rate_limits_in_pulses.cpp
                                    method_code.cpp message_names.cpp)
