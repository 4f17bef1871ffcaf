# The Python module `ascat`: the package's Python part (ascat/__init__.py)
# and its native part ascat._ascat, both laid out in <build>/python/ascat,
# which makes `PYTHONPATH=<build>/python` import it from the build tree.
set(ASCAT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/ascat)
pybind11_add_module(_ascat MODULE module.cpp)
target_link_libraries(_ascat PRIVATE ascat_cli ascat_python)
# A plug-in loaded by the module finds ascat's interface in it (the package
# loads the module with RTLD_GLOBAL).
ascat_plugin_host(_ascat)
set_target_properties(_ascat PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ASCAT_PYTHON_DIR})
configure_file(ascat/__init__.py ${ASCAT_PYTHON_DIR}/__init__.py COPYONLY)

set(ASCAT_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE PATH
    "where `cmake --install` puts the ascat Python package, under the prefix")
install(TARGETS _ascat LIBRARY DESTINATION ${ASCAT_PYTHON_INSTALL_DIR}/ascat)
install(FILES ascat/__init__.py DESTINATION ${ASCAT_PYTHON_INSTALL_DIR}/ascat)
