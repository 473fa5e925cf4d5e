# Google Benchmark programs: one executable per bench/*_bench.cc.
find_package(benchmark REQUIRED)
file(GLOB RG_BENCH_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(src ${RG_BENCH_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rg_render rg_hw benchmark::benchmark)
endforeach()
