# The model layer: what robots sense (views), the hypotheses of a run
# (Model), the scheduler's two atomic steps and the rules that check and
# apply them.  It knows geometry only.
add_library(ascat_model model.cpp view.cpp model_rules.cpp)
target_link_libraries(ascat_model PUBLIC ascat_geometry)
