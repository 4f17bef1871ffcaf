# ascat_plugin_host(<target>): makes the executable (or shared library)
# <target> a host of ascat plug-ins (docs/extending.md, "A C++ plug-in").  A
# plug-in is built without ascat's static libraries (a second copy would bring
# a second catalogue), so its undefined symbols must resolve against the
# program that loads it: the executable exports its symbols (ENABLE_EXPORTS),
# and links the libraries of the plug-in interface (geometry, model,
# algorithms) whole, so that every function of their headers is there even
# when the program itself never calls it.  Used in ascat's build (the ascat
# binary, the tests that load plug-ins) and installed with the CMake package
# for programs linking ascat::engine.
function(ascat_plugin_host target)
  # In ascat's own build the libraries are ascat_NAME; imported from the
  # package they are ascat::NAME.
  if(TARGET ascat_algorithms)
    set(libraries ascat_geometry ascat_model ascat_algorithms)
  else()
    set(libraries ascat::geometry ascat::model ascat::algorithms)
  endif()
  # A shared library (a Python extension) exports its symbols anyway; it
  # needs the whole archives only, and to be loaded with RTLD_GLOBAL.
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    set_property(TARGET ${target} PROPERTY ENABLE_EXPORTS ON)
  endif()
  # The archives whole, as one linker option ahead of the objects: the same
  # archives later on the link line then add nothing (their members are all
  # in), so nothing is defined twice.  (CMake's WHOLE_ARCHIVE link feature
  # would mark every occurrence of the libraries, and define them twice.)
  set(files)
  foreach(library IN LISTS libraries)
    list(APPEND files "$<TARGET_FILE:${library}>")
  endforeach()
  list(JOIN files "," joined)
  target_link_options(${target} PRIVATE "LINKER:--whole-archive,${joined},--no-whole-archive")
  target_link_libraries(${target} PRIVATE ${libraries})
endfunction()
