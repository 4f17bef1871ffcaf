add_library(ascat_geometry
  exact.cpp point.cpp text_io.cpp similarity.cpp segment.cpp convex_hull.cpp
  rational_sqrt.cpp configuration.cpp canonical_form.cpp integer_configuration.cpp)
# Files include "LAYER/file.hpp": from the source tree, or from include/ascat
# of an installation.
target_include_directories(ascat_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ascat>)
target_link_libraries(ascat_geometry PUBLIC CGAL::CGAL)
