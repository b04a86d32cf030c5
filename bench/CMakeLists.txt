# Benchmarks (Google Benchmark), not tests: IK-PSO against KDL's numerical IK, and batch FK throughput.
# Configure with -DGAITSWARM_BUILD_BENCHMARKS=ON; see BENCHMARKS.md for the commands and the figures.

find_package(benchmark REQUIRED)
# Debian's orocos_kdl config defines variables only (no imported target): orocos_kdl_LIBRARIES is "orocos-kdl",
# orocos_kdl_INCLUDE_DIRS holds Eigen's directory (the KDL headers themselves are in /usr/include).
find_package(orocos_kdl REQUIRED)

function(gaitswarm_bench name)
  add_executable(${name} ${name}.cpp benchcommon.h)
  if(orocos_kdl_INCLUDE_DIRS)
    target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  endif()
  target_link_libraries(${name} PRIVATE gaitswarm_core benchmark::benchmark ${orocos_kdl_LIBRARIES}
                                        gaitswarm_warnings)
endfunction()

gaitswarm_bench(bench_ik)
gaitswarm_bench(bench_fk)
