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

option(CDPR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CDPR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)

# The physics: Irvine cable, robot, the square systems and their derivatives. No solver library.
add_library(cdpr_model
  model/Closure.cpp
  model/InverseKinematicsSystem.cpp
  model/IrvineCableInverse.cpp
  model/Robot.cpp
  model/SquareSystem.cpp)
target_include_directories(cdpr_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cdpr_model PUBLIC Eigen3::Eigen)

# Newton, the Kantorovich test, IK, DK and continuation.
add_library(cdpr_kinematics
  kinematics/Continuation.cpp
  kinematics/DampedNewton.cpp
  kinematics/DirectKinematics.cpp
  kinematics/InverseKinematics.cpp
  kinematics/Kantorovich.cpp)
target_link_libraries(cdpr_kinematics PUBLIC cdpr_model)

# The question: uncertainty box and extrema problem; the backends that answer it.
add_library(cdpr_solvers
  problem/UncertaintyBox.cpp
  problem/Quantity.cpp
  problem/BuildProblem.cpp
  solvers/vertex/VertexEnumeration.cpp)
target_link_libraries(cdpr_solvers PUBLIC cdpr_kinematics)

# Interval arithmetic that is a proof, and the certification built on it.
add_library(cdpr_certify
  interval/Interval.cpp
  certify/IrvineEnclosure.cpp
  certify/IntervalSystem.cpp
  certify/Krawczyk.cpp
  certify/PreconditionedJacobian.cpp
  certify/CertifiedContinuation.cpp
  certify/BranchTube.cpp
  certify/CableFrames.cpp
  certify/QuantityEnclosure.cpp
  certify/BranchAndBound.cpp
  certify/BranchCover.cpp
  certify/Certifier.cpp)
find_package(Threads REQUIRED)
target_link_libraries(cdpr_certify PUBLIC cdpr_solvers PkgConfig::MPFR Threads::Threads)

# Files: robots and cases in, JSON out.
# The optimisation backends, their interface and the registry of every backend by name (the
# certified one included, hence after cdpr_certify).
find_package(NLopt REQUIRED)
add_library(cdpr_backends
  solvers/BackendRegistry.cpp
  solvers/BranchEvaluator.cpp
  solvers/Comparison.cpp
  solvers/FullSpaceProblem.cpp
  solvers/Starts.cpp
  solvers/Recheck.cpp
  solvers/nlopt/NloptBackends.cpp
  solvers/ipopt/IpoptBackend.cpp
  solvers/ceres/CeresBackend.cpp)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Ceres REQUIRED)
target_link_libraries(cdpr_backends PUBLIC cdpr_certify NLopt::nlopt PkgConfig::IPOPT Ceres::ceres)

add_library(cdpr_io
  io/CaseFile.cpp
  io/JsonNode.cpp
  io/RobotFile.cpp
  io/ResultJson.cpp
  io/CertificationJson.cpp
  io/ComparisonJson.cpp
  io/SuiteFile.cpp
  io/BenchReport.cpp)
target_link_libraries(cdpr_io PUBLIC cdpr_backends nlohmann_json::nlohmann_json)

add_executable(cdprbound
  cli/main.cpp
  cli/Commands.cpp
  cli/Tables.cpp)
target_link_libraries(cdprbound PRIVATE cdpr_io cdpr_backends CLI11::CLI11)

if(CDPR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CDPR_BUILD_BENCHMARKS)
  add_subdirectory(benches)
endif()
