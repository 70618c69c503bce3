# rnsplan: reactionless motion planning for free-floating spacecraft manipulators.
# Targets: rnsplan::core (library: src/ layers 1-3 and planners/), rnsplan (CLI, src/cli/),
# rnsplan_tests (GoogleTest, tests/), rnsplan_bench (Google Benchmark, bench/), rnsplan_make_missions
# (the reach-suite generator, bench/), fuzz_* (libFuzzer, fuzz/, with RNSPLAN_FUZZ).
cmake_minimum_required(VERSION 3.16)
project(rnsplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RNSPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RNSPLAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RNSPLAN_SANITIZE "Build every target with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(RNSPLAN_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only; implies ASan + UBSan)" OFF)

# --- sanitizers and fuzzing (scripts/test-sanitizers, scripts/fuzz) -------------------------
# Directory-wide, so that every project target (library, CLI, tests, fuzzers) is instrumented.
set(RNSPLAN_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                            -fno-sanitize-recover=undefined)
if(RNSPLAN_SANITIZE OR RNSPLAN_FUZZ)
  # Under ASan, Eigen stops trusting malloc's 16-byte alignment and switches its inline
  # allocator to over-allocate-and-offset; OMPL and FCL (built without ASan) keep plain malloc,
  # and an Eigen matrix allocated by one and freed by the other is a bad free. Keep Eigen's
  # allocator the same as theirs (ASan's malloc is 16-byte aligned on x86-64 too).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(RNSPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RNSPLAN_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ in a fresh build directory")
  endif()
  # Coverage instrumentation everywhere; only the harnesses link libFuzzer's main.
  add_compile_options(${RNSPLAN_SANITIZER_FLAGS} -fsanitize=fuzzer-no-link)
  add_link_options(${RNSPLAN_SANITIZER_FLAGS})
elseif(RNSPLAN_SANITIZE)
  add_compile_options(${RNSPLAN_SANITIZER_FLAGS})
  add_link_options(${RNSPLAN_SANITIZER_FLAGS})
endif()

# --- dependencies (Debian packages; scripts/setup installs them) ---------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)  # Debian libtinygltf-dev (its shared library): replay.glb
# TinyXML, urdfdom's XML parser (libtinyxml-dev comes with liburdfdom-dev): line numbers of XML errors.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TinyXML REQUIRED IMPORTED_TARGET tinyxml)
# NLopt (libnlopt-cxx-dev), the derivative-free optimizer of the excitation design (src/identify/).
pkg_check_modules(NLopt REQUIRED IMPORTED_TARGET nlopt_cxx)
# omplConfig also lists Boost's development .so links (needing extra -dev packages); libompl
# already records its Boost runtime dependencies, so link OMPL itself only.
set(RNSPLAN_OMPL_LIBRARIES ${OMPL_LIBRARIES})
list(FILTER RNSPLAN_OMPL_LIBRARIES INCLUDE REGEX "ompl")
message(STATUS "rnsplan dependencies: Eigen ${Eigen3_VERSION}, OMPL ${OMPL_VERSION}, "
               "FCL ${fcl_VERSION}, urdfdom ${urdfdom_VERSION}, CLI11 ${CLI11_VERSION}, "
               "nlohmann_json ${nlohmann_json_VERSION}, NLopt ${NLopt_VERSION}, TinyGLTF ${TinyGLTF_VERSION}")

set(RNSPLAN_WARNINGS -Wall -Wextra)

# --- core library -------------------------------------------------------------------------
file(GLOB_RECURSE RNSPLAN_CORE_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/planners/*.cpp)
list(FILTER RNSPLAN_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(rnsplan_core ${RNSPLAN_CORE_SOURCES})
add_library(rnsplan::core ALIAS rnsplan_core)
target_include_directories(rnsplan_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
# Third-party headers are system headers: their warnings are not ours.
target_include_directories(rnsplan_core SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(rnsplan_core PUBLIC Eigen3::Eigen fcl nlohmann_json::nlohmann_json
                                          ${RNSPLAN_OMPL_LIBRARIES} ${urdfdom_LIBRARIES}
                                   PRIVATE PkgConfig::TinyXML PkgConfig::NLopt)
target_compile_options(rnsplan_core PRIVATE ${RNSPLAN_WARNINGS})
target_compile_definitions(rnsplan_core PUBLIC RNSPLAN_VERSION="${PROJECT_VERSION}")

# --- command-line tool --------------------------------------------------------------------
file(GLOB RNSPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(rnsplan ${RNSPLAN_CLI_SOURCES})
target_link_libraries(rnsplan PRIVATE rnsplan::core CLI11::CLI11 TinyGLTF::TinyGLTF)
target_compile_options(rnsplan PRIVATE ${RNSPLAN_WARNINGS})
# three.js for `rnsplan replay` (Debian libjs-three), read when a page is written.
set(RNSPLAN_THREE_DIR /usr/share/javascript/three CACHE PATH "three.js (three.min.js, examples/js/controls/)")
target_compile_definitions(rnsplan PRIVATE RNSPLAN_THREE_DIR="${RNSPLAN_THREE_DIR}")
# Data files the CLI finds beside its binary (src/cli/plan_folder.hpp, shareFile): copied into the
# build tree at configure time (a change re-runs the copy) and installed under share/rnsplan/.
file(GLOB RNSPLAN_SHARE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/share/rnsplan/*)
foreach(f ${RNSPLAN_SHARE_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${CMAKE_BINARY_DIR}/share/rnsplan/${name} COPYONLY)
endforeach()
include(GNUInstallDirs)
install(TARGETS rnsplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${RNSPLAN_SHARE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/rnsplan)

# --- tests --------------------------------------------------------------------------------
if(RNSPLAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # tests/*.cpp and the hostile-input corpus tests/hostile/*.cpp (tests/malloc/ is its own program).
  file(GLOB RNSPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.cpp
                                                   ${PROJECT_SOURCE_DIR}/tests/hostile/*.cpp)
  add_executable(rnsplan_tests ${RNSPLAN_TEST_SOURCES})
  target_include_directories(rnsplan_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(rnsplan_tests PRIVATE rnsplan::core GTest::gtest GTest::gtest_main TinyGLTF::TinyGLTF)
  target_compile_options(rnsplan_tests PRIVATE ${RNSPLAN_WARNINGS})
  target_compile_definitions(rnsplan_tests PRIVATE
    RNSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RNSPLAN_CLI="$<TARGET_FILE:rnsplan>")
  add_dependencies(rnsplan_tests rnsplan)
  gtest_discover_tests(rnsplan_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60)
  # --time-limit: the work budgets, not the machine's speed (or a sanitizer's), end the searches.
  add_test(NAME regress_missions COMMAND rnsplan regress ${PROJECT_SOURCE_DIR}/missions -j 2 --time-limit 3600
                                         -o ${CMAKE_BINARY_DIR}/regress-out WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

  # No heap allocation in the dynamics hot path: its own executable, since it replaces malloc
  # for the whole process (which the sanitizers' allocator forbids: not built with them).
  if(NOT RNSPLAN_SANITIZE AND NOT RNSPLAN_FUZZ)
    add_executable(rnsplan_no_alloc_test ${PROJECT_SOURCE_DIR}/tests/malloc/test_no_alloc.cpp
                                         ${PROJECT_SOURCE_DIR}/tests/random_robot.cpp)
    target_include_directories(rnsplan_no_alloc_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(rnsplan_no_alloc_test PRIVATE rnsplan::core GTest::gtest GTest::gtest_main)
    target_compile_options(rnsplan_no_alloc_test PRIVATE ${RNSPLAN_WARNINGS})
    target_compile_definitions(rnsplan_no_alloc_test PRIVATE RNSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME rnsplan_no_alloc_test COMMAND rnsplan_no_alloc_test)
  endif()
endif()

# --- benchmarks ---------------------------------------------------------------------------
if(RNSPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB RNSPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  # The reach-suite generator is a program of its own, not a Google Benchmark.
  set(RNSPLAN_MAKE_MISSIONS_SOURCES ${PROJECT_SOURCE_DIR}/bench/make_reachable_missions.cpp
                                    ${PROJECT_SOURCE_DIR}/bench/random_spacecraft.cpp)
  list(REMOVE_ITEM RNSPLAN_BENCH_SOURCES ${RNSPLAN_MAKE_MISSIONS_SOURCES})
  add_executable(rnsplan_bench ${RNSPLAN_BENCH_SOURCES})
  target_link_libraries(rnsplan_bench PRIVATE rnsplan::core benchmark::benchmark)
  target_compile_options(rnsplan_bench PRIVATE ${RNSPLAN_WARNINGS})
  target_compile_definitions(rnsplan_bench PRIVATE RNSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# --- reach-suite generator (scripts/bench-reach, docs/benchmarks.md) ------------------------
add_executable(rnsplan_make_missions ${PROJECT_SOURCE_DIR}/bench/make_reachable_missions.cpp
                                     ${PROJECT_SOURCE_DIR}/bench/random_spacecraft.cpp)
target_link_libraries(rnsplan_make_missions PRIVATE rnsplan::core CLI11::CLI11)
target_compile_options(rnsplan_make_missions PRIVATE ${RNSPLAN_WARNINGS})

# --- fuzz harnesses -----------------------------------------------------------------------
if(RNSPLAN_FUZZ)
  foreach(harness fuzz_mission fuzz_urdf)
    add_executable(${harness} ${PROJECT_SOURCE_DIR}/fuzz/${harness}.cpp)
    target_link_libraries(${harness} PRIVATE rnsplan::core)
    target_compile_options(${harness} PRIVATE ${RNSPLAN_WARNINGS})
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${harness} PRIVATE RNSPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
