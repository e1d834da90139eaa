cmake_minimum_required(VERSION 3.18)
project(cdprbound VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Interval proofs need IEEE arithmetic: never -ffast-math (or -Ofast), and no contraction of a*b+c
# into FMA behind the code's back.
add_compile_options(-Wall -Wextra -fno-fast-math -ffp-contract=off)
# The libraries also go into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(CDPR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CDPR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The libFuzzer targets (fuzz/), clang only: every library then carries the fuzzer's coverage and
# the address and undefined-behaviour sanitizers (scripts/run-fuzz.sh builds and runs them).
option(CDPR_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
if(CDPR_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)

# One library per folder; a folder's library links only the folders below it (the order below),
# which scripts/check_layers.py checks from the includes.

# The physics: Irvine cable, robot, the square systems and their derivatives. No solver library.
add_library(cdpr_model
  model/Closure.cpp
  model/InverseKinematicsSystem.cpp
  model/IrvineCableInverse.cpp
  model/Robot.cpp
  model/SquareSystem.cpp)
target_include_directories(cdpr_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(cdpr_model PUBLIC Eigen3::Eigen)

# Newton, the Kantorovich test, IK, DK and continuation.
add_library(cdpr_kinematics
  kinematics/Continuation.cpp
  kinematics/DampedNewton.cpp
  kinematics/DirectKinematics.cpp
  kinematics/InverseKinematics.cpp
  kinematics/ClosureFamily.cpp
  kinematics/Kantorovich.cpp)
target_link_libraries(cdpr_kinematics PUBLIC cdpr_model)

# The question: the case, the uncertainty box, the quantities, the nominal solution, results.
add_library(cdpr_problem
  problem/BuildProblem.cpp
  problem/Quantity.cpp
  problem/ParameterBox.cpp
  problem/Reference.cpp
  problem/TensionLimits.cpp)
target_link_libraries(cdpr_problem PUBLIC cdpr_kinematics)

# Interval arithmetic that is a proof (outward rounding; MPFR for the elementary functions).
add_library(cdpr_interval interval/Interval.cpp)
target_link_libraries(cdpr_interval PUBLIC cdpr_model PkgConfig::MPFR)

# The certification: the model in intervals, Krawczyk, tubes, the cover, the search.
find_package(Threads REQUIRED)
add_library(cdpr_certify
  certify/IrvineEnclosure.cpp
  certify/IntervalSystem.cpp
  certify/Krawczyk.cpp
  certify/HansenSengupta.cpp
  certify/FamilyEnclosure.cpp
  certify/PreconditionedJacobian.cpp
  certify/CertifiedContinuation.cpp
  certify/BranchTube.cpp
  certify/PoseStiffness.cpp
  certify/BranchCurve.cpp
  certify/ForceDirections.cpp
  certify/PoseCell.cpp
  certify/MonotoneCell.cpp
  certify/CableForceBounds.cpp
  certify/PlanarPoseState.cpp
  certify/PlanarStiffness.cpp
  certify/PoseCellForms.cpp
  certify/PoseCellProver.cpp
  certify/BranchProof.cpp
  certify/BranchQuantity.cpp
  certify/CableFrames.cpp
  certify/QuantityEnclosure.cpp
  certify/ReferenceBranch.cpp
  certify/Bisector.cpp
  certify/BranchAndBound.cpp
  certify/BranchCover.cpp
  certify/Certifier.cpp)
target_link_libraries(cdpr_certify PUBLIC cdpr_problem cdpr_interval Threads::Threads)

# The solver interface: one Solver for every backend, its options, starts and the re-check.
add_library(cdpr_solvers
  solvers/PoseExtrema.cpp
  solvers/Recheck.cpp
  solvers/Solver.cpp
  solvers/Starts.cpp)
target_link_libraries(cdpr_solvers PUBLIC cdpr_certify)

# The two descriptions of one extremum that optimisation backends share.
add_library(cdpr_formulations
  solvers/formulations/BranchEvaluator.cpp
  solvers/formulations/FullSpaceProblem.cpp)
target_link_libraries(cdpr_formulations PUBLIC cdpr_solvers)

# The backends, one library each; those whose library is missing are listed as unavailable.
add_library(cdpr_solver_vertex solvers/vertex/VertexEnumeration.cpp solvers/vertex/VertexSolver.cpp)
target_link_libraries(cdpr_solver_vertex PUBLIC cdpr_solvers)
add_library(cdpr_solver_certified solvers/certified/CertifiedSolver.cpp)
target_link_libraries(cdpr_solver_certified PUBLIC cdpr_solver_vertex cdpr_formulations)
set(backends cdpr_solver_vertex cdpr_solver_certified)
set(backend_definitions)

# A backend on an optional library: built and registered when the library is found.
function(add_optional_backend name found source library)
  if(${found})
    add_library(cdpr_solver_${name} ${source})
    target_link_libraries(cdpr_solver_${name} PUBLIC cdpr_formulations PRIVATE ${library})
    string(TOUPPER ${name} upper)
    set(backends ${backends} cdpr_solver_${name} PARENT_SCOPE)
    set(backend_definitions ${backend_definitions} CDPR_WITH_${upper} PARENT_SCOPE)
  endif()
endfunction()
pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
add_optional_backend(ipopt IPOPT_FOUND solvers/ipopt/IpoptBackend.cpp PkgConfig::IPOPT)
find_package(NLopt QUIET)
add_optional_backend(nlopt NLopt_FOUND solvers/nlopt/NloptBackends.cpp NLopt::nlopt)
find_package(Ceres QUIET)
add_optional_backend(ceres Ceres_FOUND solvers/ceres/CeresBackend.cpp Ceres::ceres)

# Every backend by name. Users see the interface only: the backends' libraries link privately.
add_library(cdpr_registry solvers/registry/Registry.cpp)
target_link_libraries(cdpr_registry PUBLIC cdpr_solvers PRIVATE ${backends})
target_compile_definitions(cdpr_registry PRIVATE ${backend_definitions})

# Files: robots, cases and suites in; JSON documents, reports and command-line values.
add_library(cdpr_io
  io/BenchReport.cpp
  io/CaseFile.cpp
  io/CertificationJson.cpp
  io/CommandLine.cpp
  io/JsonNode.cpp
  io/ResultJson.cpp
  io/RobotFile.cpp
  io/SuiteFile.cpp)
target_link_libraries(cdpr_io PUBLIC cdpr_registry nlohmann_json::nlohmann_json)

# The arena: every backend against the certified answer, one case (compare) or a suite (bench).
add_library(cdpr_arena
  arena/Comparison.cpp
  arena/ComparisonJson.cpp
  arena/SuiteRun.cpp)
target_link_libraries(cdpr_arena PUBLIC cdpr_io)

# Worst-case maps over a grid of poses: the IK walk, the poses on every core, the map's files.
add_library(cdpr_maps
  maps/MapGrid.cpp
  maps/MapRun.cpp
  maps/MapFiles.cpp
  maps/MapSvg.cpp)
target_link_libraries(cdpr_maps PUBLIC cdpr_io)
# MPI ranks for maps on several machines: optional, a build without MPI refuses a job of ranks.
option(CDPR_WITH_MPI "maps over MPI ranks, when MPI is found" ON)
set(CDPR_MPI_BUILT 0)
if(CDPR_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  set(CDPR_MPI_BUILT 1)
  target_sources(cdpr_maps PRIVATE maps/MapRanks.cpp)
  target_link_libraries(cdpr_maps PRIVATE MPI::MPI_CXX)
else()
  target_sources(cdpr_maps PRIVATE maps/MapRanksAbsent.cpp)
endif()

# Robot files from CASPR's XML models.
find_package(tinyxml2 REQUIRED)
add_library(cdpr_caspr caspr/CasprImport.cpp)
target_link_libraries(cdpr_caspr PUBLIC cdpr_io PRIVATE tinyxml2::tinyxml2)

# The library's entry points: the operations computed for the command line, and Case (api/Case.hpp),
# the interface an installed cdprbound and the Python module offer.
add_library(cdpr_api api/Operations.cpp api/Case.cpp)
target_link_libraries(cdpr_api PUBLIC cdpr_arena)
target_include_directories(cdpr_api INTERFACE $<INSTALL_INTERFACE:include>)

add_executable(cdprbound
  cli/main.cpp
  cli/Commands.cpp
  cli/MapCommand.cpp
  cli/StopOnSignals.cpp
  cli/Tables.cpp)
target_link_libraries(cdprbound PRIVATE cdpr_api cdpr_maps cdpr_caspr CLI11::CLI11)

include(cmake/PythonModule.cmake)
include(cmake/Install.cmake)

if(CDPR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CDPR_BUILD_BENCHMARKS)
  add_subdirectory(benches)
endif()

if(CDPR_BUILD_FUZZERS)
  add_executable(cdpr_fuzz_inputs fuzz/FuzzInputs.cpp)
  target_link_libraries(cdpr_fuzz_inputs PRIVATE cdpr_io)
  target_link_options(cdpr_fuzz_inputs PRIVATE -fsanitize=fuzzer)
  add_executable(cdpr_fuzz_caspr fuzz/FuzzCaspr.cpp)
  target_link_libraries(cdpr_fuzz_caspr PRIVATE cdpr_caspr)
  target_link_options(cdpr_fuzz_caspr PRIVATE -fsanitize=fuzzer)
endif()
