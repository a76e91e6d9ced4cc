# The host program `nasdqn`: runs the paper's experiment and writes the report.
# Host code may allocate; the library it drives does not after init.
#
# Everything except main.cpp goes into nasdqn_app_core so the app's tests
# (tests/app/) link the same code the binary runs. Sources are listed by
# folder (one folder per part of the app); includes name the folder, e.g.
# "report/report.h", relative to src/. Files, directories, the clock, the
# environment and signals are reached only through platform/host.
#
# The folders are layered, top first, and every include points down:
#   cli -> run | bench -> report -> svg | optimal -> common
# A folder includes from itself and from the layers below it, never from a
# layer above nor from the other folder of its own layer; common/ is the
# bottom. tools/lib/check-app-layers checks it (ctest app_layers).
add_library(nasdqn_app_core STATIC
  # cli/: main's commands (one cmd_*.cpp each), their argument parsing,
  # live progress on stderr
  src/cli/cli_common.cpp
  src/cli/cmd_bench.cpp
  src/cli/cmd_act.cpp
  src/cli/cmd_evaluate.cpp
  src/cli/cmd_export.cpp
  src/cli/cmd_optimal.cpp
  src/cli/cmd_run.cpp
  src/cli/cmd_study.cpp
  src/cli/run_setup.cpp
  src/cli/cmd_tools.cpp
  src/cli/progress.cpp
  src/cli/train_pipe.cpp
  # run/: one training run (the loop in run_one.cpp; the files it writes in
  # run_csv, run_json, final_policies, its checkpoint and lock in
  # run_resume), the worker-thread scheduler, the agents, policy files, the
  # end-of-run lines
  src/run/agents.cpp
  src/run/final_policies.cpp
  src/run/kept_policies.cpp
  src/run/owned_trainer.cpp
  src/run/plant_pipe.cpp
  src/run/rollouts.cpp
  src/run/policy_file.cpp
  src/run/run_csv.cpp
  src/run/run_json.cpp
  src/run/run_one.cpp
  src/run/run_resume.cpp
  src/run/scenarios.cpp
  src/run/scheduler.cpp
  src/run/switch_summary.cpp
  # report/: run files read back, per-run metrics and statistics across
  # seeds, the claims, and the writers of summary.* and report.html
  src/report/combine.cpp
  src/report/cost_plane.cpp
  src/report/m4_act_cost.cpp
  src/report/published_results.cpp
  src/report/deployed_network.cpp
  src/report/json_mini.cpp
  src/report/kept_summaries.cpp
  src/report/report.cpp
  src/report/report_agents.cpp
  src/report/report_claims.cpp
  src/report/report_contents.cpp
  src/report/report_figures.cpp
  src/report/report_format.cpp
  src/report/report_html.cpp
  src/report/report_json.cpp
  src/report/report_summaries.cpp
  src/report/report_tables.cpp
  src/report/race_record.cpp
  src/report/race_tables.cpp
  src/report/return_metrics.cpp
  src/report/run_consistency.cpp
  src/report/run_parse_csv.cpp
  src/report/run_parse_json.cpp
  src/report/run_reader.cpp
  src/report/study.cpp
  src/report/study_contents.cpp
  src/report/study_report.cpp
  src/report/summary_parse.cpp
  src/report/switch_cost.cpp
  src/report/text_fields.cpp
  src/report/transfer_table.cpp
  src/report/yardstick.cpp
  # svg/: the drawing primitives and chart kinds of the report's figures
  src/svg/svg_axes.cpp
  src/svg/svg_canvas.cpp
  src/svg/svg_plot.cpp
  src/svg/svg_scatter.cpp
  src/svg/svg_strip.cpp
  # bench/: what `nasdqn bench` times: the shapes, policy_act, peak FLOP/s
  src/bench/bench_act.cpp
  src/bench/bench_race.cpp
  src/bench/bench_shapes.cpp
  src/bench/peak_flops.cpp
  # optimal/: `nasdqn optimal`, the pendulum's optimal return by DP
  src/optimal/optimal_return.cpp
  # common/: what the layers above share: strict parsing of numbers in text,
  # the parameter table (--set, config.json), the run files' formats
  # (run_files.h: the run loop writes them, the report and resume read
  # them), the statistics across seeds (the report's and the box plots')
  src/common/param_table.cpp
  src/common/stats.cpp
  src/common/text_parse.cpp)
target_include_directories(nasdqn_app_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nasdqn_app_core PUBLIC nasdqn::nasdqn nasdqn_host PRIVATE nasdqn_warnings)
target_compile_features(nasdqn_app_core PUBLIC cxx_std_17)
# Host code follows the library's float rules too: no contraction into FMA
# (the peak-FLOP measurement must count separate multiplies and adds, and
# report numbers should not depend on the CPU).
target_compile_options(nasdqn_app_core PUBLIC -ffp-contract=off)

# The stored golden hash, for `nasdqn selftest`.
file(STRINGS ${PROJECT_SOURCE_DIR}/tests/golden/golden_scenario.txt NASDQN_GOLDEN_LINE REGEX "^golden ")
string(REGEX REPLACE "^golden ([0-9a-f]+).*" "\\1" NASDQN_GOLDEN_HASH "${NASDQN_GOLDEN_LINE}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/golden/golden_scenario.txt)
target_compile_definitions(nasdqn_app_core PUBLIC NASDQN_GOLDEN_HASH="${NASDQN_GOLDEN_HASH}")

add_executable(nasdqn_cli main.cpp)
set_target_properties(nasdqn_cli PROPERTIES OUTPUT_NAME nasdqn)
target_link_libraries(nasdqn_cli PRIVATE nasdqn_app_core nasdqn_warnings)
install(TARGETS nasdqn_cli RUNTIME DESTINATION bin)

# A controller loop over an exported policy (README, "Running a policy in a
# controller"): the host twin of a firmware's main loop.
add_executable(nasdqn_controller_example controller_example.cpp)
target_link_libraries(nasdqn_controller_example PRIVATE nasdqn::nasdqn nasdqn_host nasdqn_warnings)
