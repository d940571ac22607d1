# aerl_report: reporting on finished runs. Reading runs and grouping them into rows, statistics
# (order statistics, bootstrap intervals), learning curves, Table 1 beside the published scores,
# the figures' data, the plotting script, the HTML page and the report directory.
add_library(aerl_report
  bootstrap.cc
  learning_curves.cc
  number_text.cc
  order_stats.cc
  plot_script.cc
  published_scores.cc
  report_dir.cc
  report_figures.cc
  report_html.cc
  run_records.cc
  table1.cc
  text_table.cc
  time_to_score.cc
)
target_link_libraries(aerl_report PUBLIC aerl_experiment)
