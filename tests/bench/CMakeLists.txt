# Google Benchmark targets (not tests: they assert nothing about time). Run them with
# scripts/bench.sh, which prints the ratios against the baselines measured in the same run.
find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS bench_*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE pcl_ibs_test_support benchmark::benchmark)
  target_compile_options(${name} PRIVATE ${PCL_IBS_WARNING_FLAGS})
  # The baselines (bare Qhull as the IBS runs it) are not installed: pcl_ibs/src holds them.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/pcl_ibs/src)
endforeach()
