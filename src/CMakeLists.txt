file(GLOB_RECURSE ENSKOG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/enskog/*.cpp)
add_library(enskog_lib STATIC ${ENSKOG_SOURCES})
target_include_directories(enskog_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(enskog_lib PUBLIC OpenMP::OpenMP_CXX fmt::fmt nlohmann_json::nlohmann_json PkgConfig::TOMLPP)
# errno from sqrt is never read; without it every sqrt carries a branch to libm.
target_compile_options(enskog_lib PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
if(ENSKOG_BUILD_PYTHON)
  # The Python module is a shared object that links this library in. Without semantic
  # interposition GCC still inlines and calls the library's own functions directly, as
  # in the non-PIC build.
  set_target_properties(enskog_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(enskog_lib PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endif()
