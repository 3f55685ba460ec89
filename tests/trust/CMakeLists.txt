# Trust: every input ends in a result or a clear refusal (issue 8's classes, one test each, plus a
# seeded mutation run of the loader; issue 19's limits, and validate meaning every program takes it).
trajlab_gtest(trust_tests bad_input_test.cpp joint_path_test.cpp limits_test.cpp mutation_test.cpp
              one_checker_test.cpp)
target_link_libraries(trust_tests PRIVATE trajlab_cli)
