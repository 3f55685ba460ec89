trajlab_gtest(link_tests crc16_test.cpp frame_test.cpp message_table_test.cpp messages_test.cpp pulse_quantizer_test.cpp)
