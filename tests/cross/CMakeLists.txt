# Cross-target and flag-audit checks, in every host build.
# The cross-target runs themselves live in tools/crosscheck and
# platform/cortex-m; these tests only need the build's own database.

# Every lib/ compile command: -ffp-contract=off, no fast-math family flag.
add_test(NAME flags_audit
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/audit_flags.sh ${CMAKE_BINARY_DIR}/compile_commands.json
          ${PROJECT_SOURCE_DIR}/lib)
set_tests_properties(flags_audit PROPERTIES LABELS "unit;audit")

# The audit itself: it must reject a database with a fast-math flag, a
# missing or overridden -ffp-contract=off, and one without lib/ entries.
add_test(NAME flags_audit_selftest
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/audit_flags_selftest.sh ${CMAKE_CURRENT_SOURCE_DIR}/audit_flags.sh
          ${CMAKE_CURRENT_BINARY_DIR}/audit_selftest)
set_tests_properties(flags_audit_selftest PROPERTIES LABELS "unit;audit")
