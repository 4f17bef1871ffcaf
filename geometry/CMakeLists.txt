add_library(ascat_geometry
  exact.cpp point.cpp text_io.cpp similarity.cpp segment.cpp convex_hull.cpp
  rational_sqrt.cpp configuration.cpp canonical_form.cpp integer_configuration.cpp)
target_include_directories(ascat_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ascat_geometry PUBLIC CGAL::CGAL)
