file(GLOB ENSKOG_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(enskog ${ENSKOG_APP_SOURCES})
target_link_libraries(enskog PRIVATE enskog_reproduce enskog_lib CLI11::CLI11)
target_compile_options(enskog PRIVATE -Wall -Wextra -Wpedantic)
if(ENSKOG_MPI)
  # Only the CLI links MPI (mpi_sweep.cpp); the library stays free of it.
  target_link_libraries(enskog PRIVATE MPI::MPI_CXX)
  target_compile_definitions(enskog PRIVATE ENSKOG_HAVE_MPI)
endif()
# The executable sits at build/<preset>/enskog.
set_target_properties(enskog PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS enskog RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
