# The bench tools' own scripts: the CPU-GPU forward comparison judged on synthetic histories.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME CompareForwardJudgesAgainstTheIntegrationError
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_forward_test.py)
else()
  message(STATUS "python3 not found: the bench-tool script test is not built (scripts/install-deps.sh installs it)")
endif()
