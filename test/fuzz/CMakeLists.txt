# libFuzzer targets (RG_FUZZ=ON, clang only; scripts/fuzz.sh configures build-fuzz/). Only the
# code under test is compiled here: the scenario loader (and the controller table it lists), the wire codecs of src/wire/ and hw/'s
# UDP framing, all with ASan + UBSan and libFuzzer's coverage instrumentation.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RG_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
endif()

find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

set(RG_FUZZ_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(RG_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)

add_library(rg_fuzz_code STATIC
  ${RG_ROOT}/src/core/error.cc
  ${RG_ROOT}/src/core/input_file.cc
  ${RG_ROOT}/src/control/controller_table.cc
  ${RG_ROOT}/src/scenario/scenario_loader.cc
  ${RG_ROOT}/src/scenario/scenario_schema.cc
  ${RG_ROOT}/src/scenario/list_value.cc
  ${RG_ROOT}/src/wire/mit_motor_codec.cc
  ${RG_ROOT}/src/wire/gripper_codec.cc
  ${RG_ROOT}/hw/udp_framing.cc)
target_include_directories(rg_fuzz_code PUBLIC ${RG_ROOT}/src ${RG_ROOT})
target_link_libraries(rg_fuzz_code PUBLIC yaml-cpp Eigen3::Eigen)
target_compile_options(rg_fuzz_code PUBLIC ${RG_FUZZ_SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(rg_fuzz_code PUBLIC ${RG_FUZZ_SANITIZE})

foreach(target scenario mit_motor gripper udp_framing)
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_compile_definitions(${target}_fuzz PRIVATE RG_FUZZ_ENTRY)
  target_link_libraries(${target}_fuzz PRIVATE rg_fuzz_code)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
