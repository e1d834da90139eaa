find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(cdpr_tests
  IntervalTest.cpp
  IntervalModelTest.cpp
  IrvineEnclosureTest.cpp
  BranchTubeTest.cpp
  CertifierTest.cpp
  BackendsTest.cpp
  KrawczykTest.cpp
  CertifiedContinuationTest.cpp
  IrvineCableTest.cpp
  JacobianTest.cpp
  KinematicsTest.cpp
  VertexEnumerationTest.cpp
  SpatialRobotTest.cpp
  ParameterBoxTest.cpp
  SolverInterfaceTest.cpp
  FormulationsTest.cpp
  CaseFileTest.cpp
  CoverTest.cpp
  PoseCellTest.cpp)
target_link_libraries(cdpr_tests PRIVATE cdpr_arena GTest::gtest_main)
target_compile_definitions(cdpr_tests PRIVATE CDPR_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(cdpr_tests DISCOVERY_TIMEOUT 60)

# The command line as a user meets it: exit codes and one-line errors on bad input.
add_test(NAME cli_bad_input
  COMMAND ${CMAKE_COMMAND} -E env CDPRBOUND=$<TARGET_FILE:cdprbound>
          python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.py ${PROJECT_SOURCE_DIR}/data)
add_test(NAME cli_commands
  COMMAND ${CMAKE_COMMAND} -E env CDPRBOUND=$<TARGET_FILE:cdprbound>
          python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/commands.py ${PROJECT_SOURCE_DIR}/data)
add_test(NAME cli_bench
  COMMAND ${CMAKE_COMMAND} -E env CDPRBOUND=$<TARGET_FILE:cdprbound>
          python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench.py ${PROJECT_SOURCE_DIR}/data)
# Layers that point down only: checked from the includes.
add_test(NAME layers
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME cli_hardening
  COMMAND ${CMAKE_COMMAND} -E env CDPRBOUND=$<TARGET_FILE:cdprbound>
          python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/hardening.py ${PROJECT_SOURCE_DIR}/data)
