file(GLOB ENSKOG_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(enskog ${ENSKOG_APP_SOURCES})
target_link_libraries(enskog PRIVATE enskog_lib CLI11::CLI11)
target_compile_options(enskog PRIVATE -Wall -Wextra -Wpedantic)
# The executable sits at build/<preset>/enskog.
set_target_properties(enskog PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
