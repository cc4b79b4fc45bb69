find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per label; tests carry their label so `ctest -L unit` etc. select them.
function(enskog_test_suite name label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE enskog_reproduce enskog_lib GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ENSKOG_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/reference"
                                             ENSKOG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             ENSKOG_BINARY="$<TARGET_FILE:enskog>"
                                             ENSKOG_BUILD_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} ${ARGN})
endfunction()

enskog_test_suite(enskog_unit_tests unit)
# The mpirun test, not in sanitizer builds: OpenMPI's own allocations at exit would count
# as leaks of the sanitized enskog.
if(ENSKOG_MPI AND NOT CMAKE_EXE_LINKER_FLAGS MATCHES "sanitize")
  target_compile_definitions(enskog_unit_tests PRIVATE ENSKOG_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
enskog_test_suite(enskog_physics_tests physics)
# Validation: the quick reproduction of the paper, run once as a fixture (alone:
# RUN_SERIAL), then tests that read its output. Its time depends on the CPU
# (docs/performance.md): the timeout leaves room for one 2.5 times slower than the
# slowest seen (1400 s on a 2-vCPU Intel Xeon at 2.0 GHz).
set(ENSKOG_VALIDATION_DIR ${CMAKE_BINARY_DIR}/validation)
add_test(NAME validation.reproduce_ye2005_quick
         COMMAND sh -c "rm -rf '${ENSKOG_VALIDATION_DIR}/ye2005-quick' && mkdir -p '${ENSKOG_VALIDATION_DIR}' && \
'$<TARGET_FILE:enskog>' reproduce ye2005 --quick --quiet --out '${ENSKOG_VALIDATION_DIR}/ye2005-quick' \
> '${ENSKOG_VALIDATION_DIR}/log.txt' 2>&1")
set_tests_properties(validation.reproduce_ye2005_quick PROPERTIES LABELS validation FIXTURES_SETUP ye2005_quick
                                                                  TIMEOUT 3600 RUN_SERIAL TRUE)
enskog_test_suite(enskog_validation_tests validation FIXTURES_REQUIRED ye2005_quick)
add_dependencies(enskog_validation_tests enskog)
add_dependencies(enskog_unit_tests enskog)
# cmake --install and find_package(enskog) from a consumer project (about 10 s: it
# compiles the consumer). Not in sanitizer builds, whose library needs the sanitizer's
# link flags in every consumer.
if(NOT CMAKE_EXE_LINKER_FLAGS MATCHES "sanitize")
  add_test(NAME install.find_package_consumer
           COMMAND ${CMAKE_SOURCE_DIR}/tests/install/check_install.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/install-check)
  set_tests_properties(install.find_package_consumer PROPERTIES LABELS unit TIMEOUT 300)
endif()
# Every include of src/enskog/ goes down the layers ARCHITECTURE.md states, with no cycle;
# and the check itself fails on a tree with an include that goes up.
add_test(NAME layers.includes_go_down COMMAND ${Python_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-layers
                                              ${CMAKE_SOURCE_DIR})
add_test(NAME layers.check_fails_on_an_upward_include
         COMMAND ${CMAKE_SOURCE_DIR}/tests/unit/check_layers_fails.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/layers-check)
set_tests_properties(layers.includes_go_down layers.check_fails_on_an_upward_include PROPERTIES LABELS unit)
# No system call in the step loops (strace; skipped without it): one thread on the soft
# model with each kind of driver and with cohesion, at most one call per 1000 extra steps,
# and the hard model 0.1 per unit of time (it samples twice a unit and collides thousands
# of times); the longer runs' larger output and samples take a few more (writes, brk,
# mmap: 5-18 seen). Two threads, whose list builds wake the OpenMP pool, under one a step
# (0.17 measured: the team's step makes none; a list build's region and the step after it
# on the ordinary path about 20; a step outside the team, two OpenMP regions, about five).
# Alone: a team whose threads wait for a busy core yields it.
# Not in sanitizer builds: LeakSanitizer does not run under ptrace, and the check is of
# the release build's loops.
if(NOT CMAKE_EXE_LINKER_FLAGS MATCHES "sanitize")
  set(enskog_step_calls ${CMAKE_SOURCE_DIR}/tests/unit/check_step_system_calls.sh $<TARGET_FILE:enskog>)
  set(enskog_examples ${CMAKE_SOURCE_DIR}/examples)
  add_test(NAME step_system_calls.soft_rescale
           COMMAND ${enskog_step_calls} ${enskog_examples}/paper_dense_inelastic.toml run.steps 20000 60000 1e-3
                   --set run.equilibration_steps=2000)
  add_test(NAME step_system_calls.soft_random_acceleration
           COMMAND ${enskog_step_calls} ${enskog_examples}/random_acceleration.toml run.steps 20000 60000 1e-3
                   --set run.equilibration_steps=2000)
  add_test(NAME step_system_calls.soft_cohesive
           COMMAND ${enskog_step_calls} ${enskog_examples}/cohesive.toml run.steps 20000 60000 1e-3
                   --set run.equilibration_steps=2000)
  add_test(NAME step_system_calls.hard
           COMMAND ${enskog_step_calls} ${enskog_examples}/hard_spheres.toml run.time 100 300 0.1
                   --set run.equilibration_time=5)
  add_test(NAME step_system_calls.soft_two_threads
           COMMAND ${enskog_step_calls} ${enskog_examples}/paper_dense_inelastic.toml run.steps 1000 3000 1
                   --set run.equilibration_steps=500 --set system.n_particles=16384 --set run.threads=2)
  set_tests_properties(step_system_calls.soft_rescale step_system_calls.soft_random_acceleration
                       step_system_calls.soft_cohesive step_system_calls.hard PROPERTIES LABELS unit TIMEOUT 300
                                                                                        SKIP_RETURN_CODE 77)
  set_tests_properties(step_system_calls.soft_two_threads PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77
                                                                     RUN_SERIAL TRUE)
endif()
# docs/cli.md's command reference is what the program's --help prints.
add_test(NAME docs.cli_matches_help COMMAND ${CMAKE_SOURCE_DIR}/scripts/cli-help --check $<TARGET_FILE:enskog>)
set_tests_properties(docs.cli_matches_help PROPERTIES LABELS unit)
# The LAMMPS cross-check (label validation, but not part of the ye2005_quick fixture): its
# own executable, tests that skip themselves where LAMMPS (lmp) is not installed. Each
# runs enskog and LAMMPS side by side, so it counts as two processors.
add_executable(enskog_lammps_tests validation/lammps/test_lammps_crosscheck.cpp)
target_link_libraries(enskog_lammps_tests PRIVATE enskog_lib GTest::gtest_main)
target_compile_definitions(enskog_lammps_tests PRIVATE ENSKOG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                       ENSKOG_BINARY="$<TARGET_FILE:enskog>"
                                                       ENSKOG_BUILD_DIR="${CMAKE_BINARY_DIR}")
target_compile_options(enskog_lammps_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(enskog_lammps_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation PROCESSORS 2 TIMEOUT 600)
add_dependencies(enskog_lammps_tests enskog)

# The Python module's tests (tests/python, pytest), one CTest test per file, run by the
# interpreter the module was built for with the build's python/ directory on PYTHONPATH.
if(ENSKOG_BUILD_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy, pytest" RESULT_VARIABLE enskog_python_test_deps
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT enskog_python_test_deps EQUAL 0)
    message(FATAL_ERROR "The Python tests need numpy and pytest for ${Python_EXECUTABLE} (Debian: python3-numpy "
                        "python3-pytest; scripts/setup installs them); or configure with -DENSKOG_BUILD_PYTHON=OFF")
  endif()
  file(GLOB enskog_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${enskog_python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    # No .pytest_cache or __pycache__ in the source tree.
    add_test(NAME python.${test_name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(python.${test_name} PROPERTIES LABELS unit TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
