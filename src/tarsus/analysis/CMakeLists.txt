tarsus_add_module(analysis
  SOURCES mann_whitney.cpp validation.cpp summary_stats.cpp voxel_similarity.cpp reeb_graph.cpp
          experiment_data.cpp cross_evaluation.cpp morphology.cpp compare.cpp report.cpp baseline_comparison.cpp
          svg_figures.cpp run_page.cpp
  DEPS tarsus::core tarsus::genome tarsus::shape tarsus::env tarsus::evo tarsus::run nlohmann_json::nlohmann_json
       tomlplusplus::tomlplusplus)
# The report copies its page assets from web/ (web/node_modules after `npm ci --prefix web`).
target_compile_definitions(tarsus_analysis PRIVATE TARSUS_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
