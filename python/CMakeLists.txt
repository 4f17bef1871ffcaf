# Robot algorithms written in Python (python:FILE:CLASS): the algorithm
# source over pybind11.  The library needs Python's headers only; whoever
# links it brings the interpreter (the ascat binary embeds one, the Python
# module runs inside one).
add_library(ascat_python python_rule.cpp)
target_link_libraries(ascat_python PUBLIC ascat_algorithms PRIVATE pybind11::pybind11)
