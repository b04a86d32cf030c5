# Benchmarks, not tests: IK-PSO against KDL's numerical IK, batch FK throughput, the gait engine (whole walks, and its
# per-frame IK against pagmo2), all Google Benchmark; and the swarm on standard test functions against pagmo2 (bench_pso,
# a plain program). Configure with -DGAITSWARM_BUILD_BENCHMARKS=ON; see BENCHMARKS.md.

# The robot link's frame-period jitter to a pseudo-terminal: a plain program (no Google Benchmark, KDL or pagmo).
add_executable(bench_link bench_link.cpp)
target_link_libraries(bench_link PRIVATE gaitswarm_core util gaitswarm_warnings)

find_package(benchmark REQUIRED)
# Debian's orocos_kdl config defines variables only (no imported target): orocos_kdl_LIBRARIES is "orocos-kdl",
# orocos_kdl_INCLUDE_DIRS holds Eigen's directory (the KDL headers themselves are in /usr/include).
find_package(orocos_kdl REQUIRED)

function(gaitswarm_bench name)
  add_executable(${name} ${name}.cpp benchcommon.h solvetimes.h)
  if(orocos_kdl_INCLUDE_DIRS)
    target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  endif()
  target_link_libraries(${name} PRIVATE gaitswarm_core benchmark::benchmark ${orocos_kdl_LIBRARIES}
                                        gaitswarm_warnings)
endfunction()

gaitswarm_bench(bench_ik)
gaitswarm_bench(bench_fk)

# The gait engine, and its per-frame IK against pagmo2's particle swarms (Debian libpagmo-dev): pagmo for this
# binary only.
# TBB (pagmo's own dependency) only to hold pagmo to one thread, as every other solver here.
find_package(Pagmo REQUIRED)
find_package(TBB REQUIRED)
add_executable(bench_gait bench_gait.cpp solvetimes.h)
target_link_libraries(bench_gait PRIVATE gaitswarm_core benchmark::benchmark Pagmo::pagmo TBB::tbb gaitswarm_warnings)

# The swarm itself on standard test functions against pagmo2's swarms: a plain program printing its tables.
add_executable(bench_pso bench_pso.cpp psofunctions.h)
target_link_libraries(bench_pso PRIVATE gaitswarm_core Pagmo::pagmo TBB::tbb gaitswarm_warnings)

# The physics check against real time: a plain program (one line a walk), not Google Benchmark: a run is milliseconds
# of one engine, compared over walks and settings.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE gaitswarm_core gaitswarm_warnings)

# The designer window (QBENCHMARK and timed scripted interactions), offscreen: a Qt Test program, not a test.
qt_add_executable(bench_designer bench_designer.cpp)
target_link_libraries(bench_designer PRIVATE gaitswarm_designer Qt6::Test gaitswarm_warnings)
target_include_directories(bench_designer PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/support/designerparts.h

# The tuner: tuned against the built-in walk, threads, and against pagmo2's cmaes and pso on the same problem.
add_executable(bench_tune bench_tune.cpp)
target_link_libraries(bench_tune PRIVATE gaitswarm_core Pagmo::pagmo TBB::tbb gaitswarm_warnings)
