# The engine, one folder per part (docs/architecture.md): io (files, JSON,
# checkpoints, start configurations, the monitor) → simulate; io → analysis
# (the immutable game graph and its end components) → explore (store,
# successor generators, builder) → certificate (writer, reader, checker) →
# search (questions, the fewest-robots strategy); explore → export (the game
# in DOT, PRISM's explicit files and Storm's DRN); io → reproduce (the plan and
# the report of `ascat reproduce`, which runs `ascat` commands); search → conjecture (the
# trap sets of the conjecture of Section 4); reproduce → plot (the gnuplot figures of
# the CSV files).  The questions are those of
# search/questions.def.
include(registered_names)
ascat_registered_names(question_names search/questions.def ASCAT_QUESTION)
set(question_sources)
foreach(name IN LISTS question_names)
  list(APPEND question_sources search/question_${name}.cpp)
endforeach()
add_library(ascat_engine
  io/file_io.cpp io/json_io.cpp io/checkpoint.cpp io/monitor.cpp io/start.cpp
  simulate/sample_outcome.cpp simulate/simulator.cpp
  analysis/strong_components.cpp analysis/end_components.cpp analysis/good_end_component.cpp
  analysis/symmetric_fairness.cpp
  analysis/horizon_probability.cpp analysis/expected_cost.cpp analysis/round_product.cpp
  explore/state_store.cpp explore/successor_generator.cpp explore/integer_successors.cpp
  explore/next_state_generator.cpp explore/parallel_expansion.cpp explore/explorer.cpp
  certificate/certificate.cpp certificate/certificate_check.cpp certificate/witness_writer.cpp
  certificate/concrete_path.cpp
  export/fair_product.cpp export/prism_export.cpp export/drn_export.cpp export/game_dot.cpp export/game_exports.cpp
  search/question.cpp search/question_registry.cpp search/search.cpp search/robot_subsets.cpp search/game_analysis.cpp
  ${question_sources}
  reproduce/table1.cpp reproduce/candidate_families.cpp reproduce/reproduction_plan.cpp
  reproduce/reproduction_report.cpp reproduce/least_squares_fit.cpp
  conjecture/trap_set.cpp conjecture/sequence_families.cpp conjecture/sweep_item.cpp conjecture/sweep_journal.cpp conjecture/sweep_report.cpp
  plot/csv_table.cpp plot/gnuplot.cpp plot/csv_plot.cpp
  render/playback.cpp render/view_box.cpp render/render_input.cpp render/html_player.cpp render/svg_figure.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/render/player_assets.cpp)
# The page's script and style sheet stay plain files (render/player.js,
# render/player.css); this step makes them C++ strings at build time
# (cmake/embed_text.cmake; engine/render/player_assets.hpp).
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/render/player_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/render/player_assets.cpp
          -DHEADER=engine/render/player_assets.hpp -DNAMES=kPlayerScript|kPlayerStyle
          -DFILES=${CMAKE_CURRENT_SOURCE_DIR}/render/player.js|${CMAKE_CURRENT_SOURCE_DIR}/render/player.css
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS render/player.js render/player.css ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the player's script and style sheet"
  VERBATIM)
target_link_libraries(ascat_engine PUBLIC ascat_schedulers nlohmann_json::nlohmann_json Threads::Threads)
# Only the numeric part of the expected costs uses Eigen (header-only): its
# include directory is given to that file alone.
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set_source_files_properties(analysis/expected_cost.cpp PROPERTIES INCLUDE_DIRECTORIES "${eigen_include}")
