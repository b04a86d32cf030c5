# libFuzzer targets of the file readers and the status-packet parsers (RELIABILITY.md). Configured only with
# -DGAITSWARM_FUZZ=ON and clang. `ctest -L fuzz` runs each target for a fixed number of inputs from its seed corpus
# (what CI runs); the longer run is documented in RELIABILITY.md.
set(GAITSWARM_FUZZ_RUNS 20000 CACHE STRING "Inputs each fuzz target tries under ctest -L fuzz")
set(_seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# name, longest input (bytes), dictionary, inputs under ctest (a share of GAITSWARM_FUZZ_RUNS: the simulator's
# target runs a simulation for every robot that reads, so it tries a tenth as many)
math(EXPR _sim_runs "${GAITSWARM_FUZZ_RUNS} / 10")
foreach(_spec "robot;8192;robot;${GAITSWARM_FUZZ_RUNS}" "project;8192;project;${GAITSWARM_FUZZ_RUNS}"
              "gait;65536;gait;${GAITSWARM_FUZZ_RUNS}" "status;512;status;${GAITSWARM_FUZZ_RUNS}"
              "simulate;8192;robot;${_sim_runs}" "urdf;16384;urdf;${GAITSWARM_FUZZ_RUNS}"
              "names;4096;names;${GAITSWARM_FUZZ_RUNS}")
  list(GET _spec 0 _name)
  list(GET _spec 1 _maxlen)
  list(GET _spec 2 _dict)
  list(GET _spec 3 _runs)
  add_executable(fuzz_${_name} fuzz_${_name}.cpp fuzzsupport.h)
  target_link_libraries(fuzz_${_name} PRIVATE gaitswarm_core gaitswarm_warnings)
  target_include_directories(fuzz_${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
  # New inputs go to a corpus in the build tree; the committed seeds are only read.
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${_name})
  file(MAKE_DIRECTORY ${_work})
  add_test(NAME fuzz_${_name}
           COMMAND fuzz_${_name} -runs=${_runs} -max_len=${_maxlen} -timeout=10 -rss_limit_mb=4096
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/${_dict}.dict -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${_work} ${_seeds}/${_name})
  set_tests_properties(fuzz_${_name} PROPERTIES LABELS fuzz TIMEOUT 1200)
endforeach()
