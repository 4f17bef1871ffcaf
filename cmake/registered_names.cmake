# ascat_registered_names(<var> <file> <macro>): the NAMEs of the lines
# `<macro>(NAME)` of a registry list (algorithms/algorithms.def,
# engine/search/questions.def), in their order.  The list is the one place a
# new algorithm or question is named: the C++ registry expands it with the
# preprocessor, the build reads it here, and editing it reconfigures.
function(ascat_registered_names var file macro)
  get_filename_component(path "${file}" ABSOLUTE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${path}")
  file(STRINGS "${path}" lines REGEX "^${macro}\\(")
  set(names)
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^${macro}\\(([a-z][a-z0-9_]*)\\)$")
      message(FATAL_ERROR "${path}: malformed line '${line}' (expected ${macro}(name))")
    endif()
    list(APPEND names "${CMAKE_MATCH_1}")
  endforeach()
  set(${var} "${names}" PARENT_SCOPE)
endfunction()
