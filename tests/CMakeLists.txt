find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per label; tests carry their label so `ctest -L unit` etc. select them.
function(enskog_test_suite name label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE enskog_lib GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ENSKOG_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/reference"
                                             ENSKOG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             ENSKOG_BINARY="$<TARGET_FILE:enskog>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

enskog_test_suite(enskog_unit_tests unit)
enskog_test_suite(enskog_physics_tests physics)
add_dependencies(enskog_unit_tests enskog)
