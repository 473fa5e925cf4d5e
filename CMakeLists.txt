cmake_minimum_required(VERSION 3.22)
project(reflexgrasp LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(RG_WERROR "Treat warnings as errors (CI)" OFF)
option(RG_BUILD_TESTS "Build the tests" ON)
option(RG_BUILD_BENCH "Build the benchmarks" ON)

# A clean build in half the CPU time: each library compiles as a few large translation units, so
# the heavy headers (CLI11 2.1 is header-only, Eigen, MuJoCo, nlohmann/json) are parsed and their
# inline code generated once per batch rather than once per file. The test binaries too (gtest on
# top): a batch merges its files' anonymous namespaces, so a helper several test files need lives
# once in test/support/, and two helpers of one binary never share a name. Developers who rebuild
# one file at a time may prefer -DRG_UNITY_BUILD=OFF.
option(RG_UNITY_BUILD "Compile each target as a few large translation units" ON)
if(RG_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()

option(RG_FUZZ "Build only the libFuzzer targets of test/fuzz (clang; scripts/fuzz.sh)" OFF)
option(RG_SANITIZE "Build everything with AddressSanitizer + UBSan (scripts/test.sh: build-asan)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 at -O2/-O3 reports -Wrestrict inside libstdc++ for `"literal" + std::string` (GCC bug
# 105329, fixed in 13): where it fires depends on what the unity build puts in one translation
# unit, so a new file elsewhere can break -Werror; the warning is off for that compiler only
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(RG_WERROR)
  add_compile_options(-Werror)
endif()

if(RG_FUZZ)
  add_subdirectory(test/fuzz)
  return()
endif()

if(RG_SANITIZE)
  # UBSan findings abort like ASan's (no recover), so ctest sees them as failures
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's mujocoConfig.cmake points at a qhull include directory no package installs, so the
# library is located directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
                                                INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# the derivative-free optimiser of `reflexgrasp tune` (Debian libnlopt-cxx-dev)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)

set(RG_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# One library per layer of docs/design.md ("Layers"), each linking only the layers its folder may
# include, so the linker enforces what scripts/check-layers.sh checks in the sources: core/,
# control/, wire/ and scenario/ never link MuJoCo, and the CAN backend (rg_hw) links no MuJoCo,
# cairo, NLopt or GL (ctest `hw_links_no_simulation` reads its link line).
function(rg_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC src)
  target_link_libraries(${name} PUBLIC ${L_LIBS})
endfunction()

file(GLOB RG_CORE_SRC CONFIGURE_DEPENDS src/core/*.cc)
rg_layer(rg_core SOURCES ${RG_CORE_SRC} LIBS Threads::Threads)
# where the CLI and tests find models/ and scenarios/ when run from the build tree
target_compile_definitions(rg_core PUBLIC RG_SOURCE_DIR="${RG_SOURCE_DIR}")

file(GLOB RG_CONTROL_SRC CONFIGURE_DEPENDS src/control/*.cc)
rg_layer(rg_control SOURCES ${RG_CONTROL_SRC} LIBS rg_core Eigen3::Eigen)

# the pure CAN codecs and config (no I/O, no linux/can.h): below rg_sim and rg_hw, so the
# simulation's sim.wire_codecs option quantizes with the very code the hardware backend sends
file(GLOB RG_WIRE_SRC CONFIGURE_DEPENDS src/wire/*.cc)
rg_layer(rg_wire SOURCES ${RG_WIRE_SRC} LIBS rg_core)

file(GLOB RG_SCENARIO_SRC CONFIGURE_DEPENDS src/scenario/*.cc)
rg_layer(rg_scenario SOURCES ${RG_SCENARIO_SRC} LIBS rg_control rg_wire yaml-cpp)

file(GLOB RG_SIM_SRC CONFIGURE_DEPENDS src/sim/*.cc)
rg_layer(rg_sim SOURCES ${RG_SIM_SRC} LIBS rg_scenario rg_wire mujoco::mujoco)

# offscreen rendering and the RGB-D camera: the only layers that need GL (OSMesa by default)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# the live viewer's window (reflexgrasp view); it needs a display only when it runs
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
file(GLOB RG_RENDER_SRC CONFIGURE_DEPENDS src/render/*.cc)
# EGL needs no link line: it is loaded at run time when selected (src/render/gl_context.h)
rg_layer(rg_render SOURCES ${RG_RENDER_SRC} LIBS rg_sim PkgConfig::CAIRO PkgConfig::OSMESA PkgConfig::PNG
         PkgConfig::GLFW ${CMAKE_DL_LIBS})
file(GLOB RG_VISION_SRC CONFIGURE_DEPENDS src/vision/*.cc)
rg_layer(rg_vision SOURCES ${RG_VISION_SRC} LIBS rg_render)

# one grasp trial and its outcome (no GL)
file(GLOB RG_TRIAL_SRC CONFIGURE_DEPENDS src/trial/*.cc)
rg_layer(rg_trial SOURCES ${RG_TRIAL_SRC} LIBS rg_sim rg_wire)
# what studies write: trials.csv, summary.json, the figures (cairo), the verdict and CI reports
file(GLOB RG_RESULTS_SRC CONFIGURE_DEPENDS src/results/*.cc)
rg_layer(rg_results SOURCES ${RG_RESULTS_SRC} LIBS rg_trial nlohmann_json::nlohmann_json
         PkgConfig::CAIRO)
# the grid and clutter studies (the clutter planner's camera: render and vision) and the sweeps
# of grid studies (`tune`'s optimiser: NLopt)
file(GLOB RG_STUDY_SRC CONFIGURE_DEPENDS src/study/*.cc)
rg_layer(rg_study SOURCES ${RG_STUDY_SRC} LIBS rg_results rg_vision PkgConfig::NLOPT)

# the hardware backend: the only code that includes linux/can.h; the emulator (the robot's side,
# played by the simulation) sits above rg_sim in a library of its own
file(GLOB RG_HW_SRC CONFIGURE_DEPENDS hw/*.cc)
list(REMOVE_ITEM RG_HW_SRC ${CMAKE_CURRENT_SOURCE_DIR}/hw/emulator.cc)
rg_layer(rg_hw SOURCES ${RG_HW_SRC} LIBS rg_scenario rg_wire)
target_include_directories(rg_hw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
rg_layer(rg_emulator SOURCES hw/emulator.cc LIBS rg_hw rg_sim)

file(GLOB RG_APP_SRC CONFIGURE_DEPENDS src/app/*.cc)
add_executable(reflexgrasp ${RG_APP_SRC})
target_link_libraries(reflexgrasp PRIVATE rg_study rg_emulator CLI11::CLI11)
# every command includes CLI11: two batches keep both cores of a first build busy
set_target_properties(reflexgrasp PROPERTIES UNITY_BUILD_BATCH_SIZE 7)

if(RG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # a test binary per layer, each linking only its layer and what is below it: the control
  # tests need neither MuJoCo nor GL. `reflexgrasp_tests` builds them all.
  add_library(rg_test_support OBJECT test/support/allocation_counter.cc)
  target_include_directories(rg_test_support PRIVATE test)
  set(RG_TEST_BINARIES)
  function(rg_add_tests name)
    cmake_parse_arguments(T "NEEDS_CLI" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:rg_test_support>)
    target_include_directories(${name} PRIVATE test)
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
    if(T_NEEDS_CLI)
      target_compile_definitions(${name} PRIVATE RG_CLI_PATH="$<TARGET_FILE:reflexgrasp>")
      add_dependencies(${name} reflexgrasp)
    endif()
    # a skipped test (GTEST_SKIP: e.g. no Xvfb for the viewer) shows as skipped, not passed
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900
                         SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
    set(RG_TEST_BINARIES ${RG_TEST_BINARIES} ${name} PARENT_SCOPE)
  endfunction()

  # a test binary per folder of test/ (docs/design.md, "Layers"), each linking only its layer and
  # what is below it: tests_control needs neither MuJoCo nor GL
  function(rg_add_test_folder folder)
    cmake_parse_arguments(F "NEEDS_CLI" "" "LIBS" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS test/${folder}/*_test.cc)
    if(F_NEEDS_CLI)
      rg_add_tests(tests_${folder} NEEDS_CLI SOURCES ${sources} LIBS ${F_LIBS})
    else()
      rg_add_tests(tests_${folder} SOURCES ${sources} LIBS ${F_LIBS})
    endif()
    set(RG_TEST_BINARIES ${RG_TEST_BINARIES} PARENT_SCOPE)
  endfunction()
  rg_add_test_folder(core LIBS rg_core)
  rg_add_test_folder(control LIBS rg_control)
  rg_add_test_folder(scenario LIBS rg_scenario)
  rg_add_test_folder(wire LIBS rg_wire rg_scenario)
  rg_add_test_folder(sim NEEDS_CLI LIBS rg_sim)
  # the video and viewer tests replay a trial and a study's cell
  rg_add_test_folder(render NEEDS_CLI LIBS rg_render rg_study)
  # controller_property_test checks the commands against hw/'s limiter
  rg_add_test_folder(trial NEEDS_CLI LIBS rg_trial rg_hw)
  rg_add_test_folder(results LIBS rg_results)
  rg_add_test_folder(study NEEDS_CLI LIBS rg_study)
  rg_add_test_folder(hw NEEDS_CLI LIBS rg_emulator rg_study)

  # the fuzz targets' bodies, without libFuzzer: test/fuzz/corpus_replay_test.cc replays the corpus
  # (the loader, the wire codecs and hw/'s UDP framing)
  file(GLOB RG_TESTS_FUZZ CONFIGURE_DEPENDS test/fuzz/*_test.cc test/fuzz/*_fuzz.cc)
  rg_add_tests(tests_fuzz SOURCES ${RG_TESTS_FUZZ} LIBS rg_hw)

  # the command line from outside (test/app, test/cli): only the executable
  file(GLOB RG_TESTS_APP CONFIGURE_DEPENDS test/app/*_test.cc test/cli/*_test.cc)
  rg_add_tests(tests_app NEEDS_CLI SOURCES ${RG_TESTS_APP} LIBS)
  target_compile_definitions(tests_app PRIVATE RG_SOURCE_DIR="${RG_SOURCE_DIR}")

  # a program of rg_hw alone, whose link line ctest reads (scripts/check-links.sh)
  add_executable(hw_link_probe test/hw/hw_link_probe.cc)
  target_link_libraries(hw_link_probe PRIVATE rg_hw)
  target_link_options(hw_link_probe PRIVATE -Wl,--no-as-needed)
  add_test(NAME hw_links_no_simulation COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check-links.sh
                                               $<TARGET_FILE:hw_link_probe>)
  set(RG_TEST_BINARIES ${RG_TEST_BINARIES} hw_link_probe)

  add_custom_target(reflexgrasp_tests DEPENDS ${RG_TEST_BINARIES})
  # the include rules of docs/design.md ("Layers"), and no file naming a path outside the repository
  add_test(NAME layer_includes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check-layers.sh
                                       ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME repository_paths COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check-paths.sh
                                         ${CMAKE_CURRENT_SOURCE_DIR})
endif()

if(RG_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
