# The Python module `enskog`: a pybind11 wrapper of enskog_lib, nothing more. It lands in
# ${CMAKE_BINARY_DIR}/python/, so PYTHONPATH=build/release/python makes it importable.
# NO_EXTRAS: no -flto (the bindings are not hot, and an LTO link is slow on 2 cores).
pybind11_add_module(enskog_python MODULE NO_EXTRAS module.cpp run.cpp theory.cpp convert.cpp)
target_link_libraries(enskog_python PRIVATE enskog_lib)
target_compile_options(enskog_python PRIVATE -Wall -Wextra)
set_target_properties(enskog_python PROPERTIES OUTPUT_NAME enskog LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# cmake --install puts it where Debian's python3 looks under /usr (elsewhere, add that
# directory to PYTHONPATH).
install(TARGETS enskog_python LIBRARY DESTINATION lib/python3/dist-packages)
