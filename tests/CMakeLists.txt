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
  PoseCellTest.cpp
  MonotoneCellTest.cpp
  HansenSenguptaTest.cpp
  SecondOrderJetTest.cpp
  ForceDirectionsTest.cpp
  PlatformLoadTest.cpp
  GeometryParametersTest.cpp
  RegionTest.cpp
  IkFamilyTest.cpp
  TensionLimitsTest.cpp)
target_link_libraries(cdpr_tests PRIVATE cdpr_arena GTest::gtest_main)
target_compile_definitions(cdpr_tests PRIVATE CDPR_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(cdpr_tests DISCOVERY_TIMEOUT 60)

# The command line as a user meets it: exit codes and one-line errors on bad input, the
# commands end to end, bench's files, hostile input (and every field of a case or robot file
# mutated), stops from outside, properties of random valid cases, cases whose extrema lie off the
# vertices.
foreach(script bad_input commands bench hardening mutations interrupt properties map caspr interior)
  add_test(NAME cli_${script}
    COMMAND ${CMAKE_COMMAND} -E env CDPRBOUND=$<TARGET_FILE:cdprbound> CDPR_MPI=${CDPR_MPI_BUILT}
            python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script}.py ${PROJECT_SOURCE_DIR}/data)
endforeach()
# The installed package, used by a project of its own (tests/consumer), built with this build's
# flags (a sanitized build's libraries need the sanitizers at the consumer's link too).
add_test(NAME cli_consumer
  COMMAND ${CMAKE_COMMAND} -E env CDPRBOUND=$<TARGET_FILE:cdprbound> CMAKE=${CMAKE_COMMAND}
          "CONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
          "CONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}" python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/consumer.py ${PROJECT_SOURCE_DIR}/data
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
# The Python module with pytest, where the build has it (the system interpreter's pytest).
if(CDPR_PYTHON_BUILT)
  add_test(NAME python_module
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
            CDPRBOUND=$<TARGET_FILE:cdprbound> CDPR_DATA=${PROJECT_SOURCE_DIR}/data
            ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  # The documentation's example runs as written.
  add_test(NAME python_error_budget_example
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
            ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/error_budget.py
            ${CMAKE_BINARY_DIR}/error-budget.svg)
endif()
# Layers that point down only: checked from the includes.
add_test(NAME layers
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/layers.py ${PROJECT_SOURCE_DIR})
